#pragma once
// What the harnesses check besides "no crash, no sanitizer report": a named invariant that aborts
// with a message (libFuzzer then saves the input), and the well-formedness of the JSON pointers
// that field errors carry.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "core/field_error.hpp"

namespace scree::fuzz {

// Aborts with "fuzz invariant broken: <what>" when `ok` is false.
void check(bool ok, std::string_view what);

// The input as text (bytes as they are).
inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// The document, or nullopt-like discarded JSON for text that is not JSON (never throws).
nlohmann::json parse_json(std::string_view text);

// Every pointer is "" or an RFC 6901 pointer ('/'-separated tokens, '~' only as "~0" or "~1").
void check_pointers(const FieldErrors& errors, std::string_view where);

// As check_pointers, and each pointer's parent (the pointer without its last token) names a
// value of `doc`: an error is reported on a field that exists or on a missing member of one.
void check_pointers_within(const FieldErrors& errors, const nlohmann::json& doc, std::string_view where);

}  // namespace scree::fuzz
