#pragma once
// Reading one JSON object field by field while collecting every problem as a FieldError with the
// RFC 6901 pointer of the bad field. A reader marks the keys it consumes; finish() reports the
// rest as unknown (typos). Absent optional fields leave the caller's default in place.
#include <array>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/field_error.hpp"
#include "core/json_pointer.hpp"

namespace scree::spec_json {

// Allowed range of a number; describe() gives the message "must be ..." of a violation.
struct Bounds {
  enum class Edge { none, inclusive, exclusive };
  Edge lower = Edge::none;
  double lower_value = 0.0;
  Edge upper = Edge::none;
  double upper_value = 0.0;

  static Bounds any() { return {}; }
  static Bounds positive() { return {Edge::exclusive, 0.0, Edge::none, 0.0}; }      // > 0
  static Bounds non_negative() { return {Edge::inclusive, 0.0, Edge::none, 0.0}; }  // >= 0

  bool contains(double value) const;
  std::string describe() const;  // e.g. "must be > 0", "must be in (0, 1]"
};

// Shortest decimal text that reads back as the same double ("0.02", "10", "1e+09").
std::string format_number(double value);

// RFC 6901 pointers of the fields a reader visits (core/json_pointer.hpp).
using ::scree::child_pointer;

enum class Need { optional, required };

class ObjectReader {
 public:
  // `value` == nullptr: the object is absent, so every optional field keeps its default and every
  // required one is reported. A present non-object is reported ("must be an object").
  ObjectReader(const nlohmann::json* value, std::string pointer, FieldErrors& errors);

  // The object is usable: absent or an object. Field reads on an unusable object do nothing.
  bool usable() const { return usable_; }
  const std::string& pointer() const { return pointer_; }
  std::string pointer_to(std::string_view key) const { return child_pointer(pointer_, key); }
  FieldErrors& errors() { return errors_; }
  void error(std::string_view key, std::string message);

  bool has(std::string_view key) const;

  // Each read returns true when `out` holds a usable value afterwards: a valid present value, or
  // the caller's default of an absent optional field. On false the error is recorded.
  bool number(std::string_view key, double& out, Bounds bounds, Need need = Need::optional);
  bool unsigned_integer(std::string_view key, std::uint64_t& out, Need need = Need::optional);
  bool string(std::string_view key, std::string& out, Need need = Need::optional);
  bool choice(std::string_view key, std::string& out, std::initializer_list<std::string_view> allowed);
  // Three finite numbers [a, b, c] (a position or velocity); `unit` names them in messages ("m/s").
  bool finite_triple(std::string_view key, std::array<double, 3>& out, std::string_view unit,
                     Need need = Need::optional);

  // A child value of any type, marked as known; nullptr when absent (or the object is unusable).
  // `need` == required reports an absent key.
  const nlohmann::json* child(std::string_view key, Need need = Need::optional);
  // A child that must be an array; nullptr when absent or not an array (the latter reported).
  const nlohmann::json* array(std::string_view key, Need need = Need::optional);

  // Reports every key of the object that no read consumed as "unknown field".
  void finish();

 private:
  const nlohmann::json* present(std::string_view key, Need need);

  const nlohmann::json* object_;  // nullptr when absent or not an object
  std::string pointer_;
  FieldErrors& errors_;
  bool usable_ = true;
  std::vector<std::string> known_;
};

}  // namespace scree::spec_json
