#include "spec/json_fields.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace scree::spec_json {

bool Bounds::contains(double value) const {
  if (lower == Edge::inclusive && !(value >= lower_value)) return false;
  if (lower == Edge::exclusive && !(value > lower_value)) return false;
  if (upper == Edge::inclusive && !(value <= upper_value)) return false;
  if (upper == Edge::exclusive && !(value < upper_value)) return false;
  return true;
}

std::string Bounds::describe() const {
  if (lower != Edge::none && upper != Edge::none) {
    return std::string("must be in ") + (lower == Edge::inclusive ? "[" : "(") + format_number(lower_value) + ", " +
           format_number(upper_value) + (upper == Edge::inclusive ? "]" : ")");
  }
  if (lower != Edge::none) {
    return std::string("must be ") + (lower == Edge::inclusive ? ">= " : "> ") + format_number(lower_value);
  }
  if (upper != Edge::none) {
    return std::string("must be ") + (upper == Edge::inclusive ? "<= " : "< ") + format_number(upper_value);
  }
  return "must be a finite number";
}

std::string format_number(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

ObjectReader::ObjectReader(const nlohmann::json* value, std::string pointer, FieldErrors& errors)
    : object_(value), pointer_(std::move(pointer)), errors_(errors) {
  if (value != nullptr && !value->is_object()) {
    errors_.push_back({pointer_, "must be an object"});
    object_ = nullptr;
    usable_ = false;
  }
}

void ObjectReader::error(std::string_view key, std::string message) {
  errors_.push_back({pointer_to(key), std::move(message)});
}

bool ObjectReader::has(std::string_view key) const { return object_ != nullptr && object_->contains(key); }

const nlohmann::json* ObjectReader::present(std::string_view key, Need need) {
  if (!usable_) return nullptr;
  known_.emplace_back(key);
  if (object_ != nullptr) {
    const auto it = object_->find(key);
    if (it != object_->end()) return &*it;
  }
  if (need == Need::required) error(key, "required");
  return nullptr;
}

bool ObjectReader::number(std::string_view key, double& out, Bounds bounds, Need need) {
  const nlohmann::json* value = present(key, need);
  if (value == nullptr) return usable_ && need == Need::optional;
  if (!value->is_number()) {
    error(key, "must be a number");
    return false;
  }
  const double v = value->get<double>();
  if (!std::isfinite(v)) {
    error(key, "must be a finite number");
    return false;
  }
  if (!bounds.contains(v)) {
    error(key, bounds.describe());
    return false;
  }
  out = v;
  return true;
}

bool ObjectReader::unsigned_integer(std::string_view key, std::uint64_t& out, Need need) {
  const nlohmann::json* value = present(key, need);
  if (value == nullptr) return usable_ && need == Need::optional;
  if (value->is_number_unsigned()) {
    out = value->get<std::uint64_t>();
    return true;
  }
  // A signed integer that is not negative (a document built in code rather than parsed).
  if (value->is_number_integer() && value->get<std::int64_t>() >= 0) {
    out = static_cast<std::uint64_t>(value->get<std::int64_t>());
    return true;
  }
  // JSON Schema counts 3.0 as an integer; accept integral floats that fit in 64 bits.
  if (value->is_number_float()) {
    const double v = value->get<double>();
    if (std::isfinite(v) && v >= 0.0 && v < 0x1.0p64 && std::floor(v) == v) {
      out = static_cast<std::uint64_t>(v);
      return true;
    }
  }
  error(key, "must be a non-negative integer");
  return false;
}

bool ObjectReader::string(std::string_view key, std::string& out, Need need) {
  const nlohmann::json* value = present(key, need);
  if (value == nullptr) return usable_ && need == Need::optional;
  if (!value->is_string()) {
    error(key, "must be a string");
    return false;
  }
  out = value->get<std::string>();
  return true;
}

bool ObjectReader::choice(std::string_view key, std::string& out, std::initializer_list<std::string_view> allowed) {
  std::string text = out;
  if (!string(key, text)) return false;
  if (std::find(allowed.begin(), allowed.end(), text) == allowed.end()) {
    std::string message = "must be one of ";
    bool first = true;
    for (const auto option : allowed) {
      message += first ? "\"" : ", \"";
      message += option;
      message += '"';
      first = false;
    }
    error(key, std::move(message));
    return false;
  }
  out = std::move(text);
  return true;
}

bool ObjectReader::finite_triple(std::string_view key, std::array<double, 3>& out, std::string_view unit, Need need) {
  const nlohmann::json* v = present(key, need);
  if (v == nullptr) return need == Need::optional && usable_;
  if (!v->is_array() || v->size() != 3) {
    error(key, "must be three finite numbers (" + std::string(unit) + ")");
    return false;
  }
  bool ok = true;
  std::array<double, 3> values = out;
  for (std::size_t d = 0; d < 3; ++d) {
    if ((*v)[d].is_number() && std::isfinite((*v)[d].get<double>())) {
      values[d] = (*v)[d].get<double>();
    } else {
      errors_.push_back({child_pointer(pointer_to(key), d), "must be a finite number (" + std::string(unit) + ")"});
      ok = false;
    }
  }
  if (ok) out = values;
  return ok;
}

const nlohmann::json* ObjectReader::child(std::string_view key, Need need) { return present(key, need); }

const nlohmann::json* ObjectReader::array(std::string_view key, Need need) {
  const nlohmann::json* value = present(key, need);
  if (value != nullptr && !value->is_array()) {
    error(key, "must be an array");
    return nullptr;
  }
  return value;
}

void ObjectReader::finish() {
  if (object_ == nullptr) return;
  for (const auto& item : object_->items()) {
    if (std::find(known_.begin(), known_.end(), item.key()) == known_.end()) {
      errors_.push_back({pointer_to(item.key()), "unknown field"});
    }
  }
}

}  // namespace scree::spec_json
