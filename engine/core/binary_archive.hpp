#pragma once
// A small binary archive for exact snapshots of a run (checkpoints, cached settled tanks):
// values are stored as their bytes, so every double reads back bitwise. Little-endian x86-64
// layout; the file formats that use it carry a magic, a version and a checksum (checkpoint.hpp).
#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace scree {

// A malformed, truncated or foreign archive.
class ArchiveError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// FNV-1a, 64 bit (Fowler, Noll, Vo; IETF draft-eastlake-fnv): detects corruption, not tampering.
std::uint64_t fnv1a64(std::string_view bytes);

class ArchiveWriter {
 public:
  template <class T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const char*>(&v);
    bytes_.append(p, sizeof(T));
  }
  template <class T>
  void vector(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    value<std::uint64_t>(v.size());
    bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void string(std::string_view s) {
    value<std::uint64_t>(s.size());
    bytes_.append(s.data(), s.size());
  }
  // Optional values as two arrays: the flags, then the values (0 where absent).
  template <class T>
  void optionals(const std::vector<std::optional<T>>& v) {
    std::vector<std::uint8_t> has(v.size());
    std::vector<T> values(v.size(), T{});
    for (std::size_t i = 0; i < v.size(); ++i) {
      has[i] = v[i].has_value();
      if (v[i]) values[i] = *v[i];
    }
    vector(has);
    vector(values);
  }
  const std::string& bytes() const { return bytes_; }
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

class ArchiveReader {
 public:
  // `what` names the archive in error messages (e.g. the file).
  ArchiveReader(std::string_view bytes, std::string what) : bytes_(bytes), what_(std::move(what)) {}

  template <class T>
  T value() {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    T v;
    std::memcpy(&v, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  template <class T>
  std::vector<T> vector(std::uint64_t max_count) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto n = value<std::uint64_t>();
    if (n > max_count)
      fail("an array of " + std::to_string(n) + " entries (at most " + std::to_string(max_count) + ")");
    need(n * sizeof(T));
    std::vector<T> v(n);
    if (n > 0) std::memcpy(v.data(), bytes_.data() + at_, n * sizeof(T));
    at_ += n * sizeof(T);
    return v;
  }
  std::string string(std::uint64_t max_length) {
    const auto n = value<std::uint64_t>();
    if (n > max_length) fail("a text of " + std::to_string(n) + " bytes (at most " + std::to_string(max_length) + ")");
    need(n);
    std::string s(bytes_.substr(at_, n));
    at_ += n;
    return s;
  }
  template <class T>
  std::vector<std::optional<T>> optionals(std::uint64_t max_count) {
    const auto has = vector<std::uint8_t>(max_count);
    const auto values = vector<T>(max_count);
    if (has.size() != values.size()) fail("optional values whose flags and values differ in length");
    std::vector<std::optional<T>> v(has.size());
    for (std::size_t i = 0; i < v.size(); ++i)
      if (has[i]) v[i] = values[i];
    return v;
  }
  bool at_end() const { return at_ == bytes_.size(); }
  std::size_t offset() const { return at_; }
  [[noreturn]] void fail(const std::string& message) const {
    throw ArchiveError(what_ + ": " + message + " at byte " + std::to_string(at_));
  }

 private:
  void need(std::uint64_t n) const {
    if (n > bytes_.size() - at_) fail("truncated (" + std::to_string(n) + " more bytes needed)");
  }
  std::string_view bytes_;
  std::string what_;
  std::size_t at_ = 0;
};

}  // namespace scree
