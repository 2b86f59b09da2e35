#include "fuzz_check.hpp"

#include <cstdio>
#include <cstdlib>

namespace scree::fuzz {

void check(bool ok, std::string_view what) {
  if (ok) return;
  std::fprintf(stderr, "fuzz invariant broken: %.*s\n", static_cast<int>(what.size()), what.data());
  std::abort();
}

nlohmann::json parse_json(std::string_view text) { return nlohmann::json::parse(text, nullptr, false); }

namespace {
bool well_formed(const std::string& pointer) {
  if (pointer.empty()) return true;
  if (pointer.front() != '/') return false;
  for (std::size_t i = 0; i < pointer.size(); ++i)
    if (pointer[i] == '~' && (i + 1 == pointer.size() || (pointer[i + 1] != '0' && pointer[i + 1] != '1')))
      return false;
  return true;
}
}  // namespace

void check_pointers(const FieldErrors& errors, std::string_view where) {
  for (const FieldError& e : errors)
    check(well_formed(e.pointer),
          std::string(where) + ": malformed JSON pointer '" + e.pointer + "' (" + e.message + ")");
}

void check_pointers_within(const FieldErrors& errors, const nlohmann::json& doc, std::string_view where) {
  check_pointers(errors, where);
  for (const FieldError& e : errors) {
    if (e.pointer.empty()) continue;
    const std::string parent = e.pointer.substr(0, e.pointer.rfind('/'));
    bool found = false;
    try {
      found = doc.contains(nlohmann::json::json_pointer(parent));
    } catch (const nlohmann::json::exception&) {
      found = false;  // e.g. a token that is not an index into an array
    }
    check(parent.empty() || found, std::string(where) + ": error at '" + e.pointer +
                                       "' whose parent is not in the document (" + e.message + ")");
  }
}

}  // namespace scree::fuzz
