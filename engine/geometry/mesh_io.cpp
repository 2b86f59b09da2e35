#include "geometry/mesh_io.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <unordered_map>
#include <utility>

#include "geometry/geotiff_terrain.hpp"
#include "geometry/raster_terrain.hpp"

namespace scree {
namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

// ---------------------------------------------------------------------------------------------
// Text helpers shared by ASCII STL and OBJ.

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

char lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (lower(a[k]) != lower(b[k])) return false;
  }
  return true;
}

// A token for a message: at most 40 characters, bytes that are not printable ASCII as '?'.
std::string shown(std::string_view token) {
  std::string s(token.substr(0, 40));
  for (char& c : s) {
    if (c < 0x20 || c > 0x7e) c = '?';
  }
  if (token.size() > 40) s += "...";
  return s;
}

// A whole token as a double (decimal or scientific; "nan"/"inf" parse and are rejected by the
// callers that need finite values; a leading '+' is accepted). False when it is not a number.
bool parse_double(std::string_view token, double& value) {
  if (token.size() > 1 && token[0] == '+' && token[1] != '-' && token[1] != '+') token.remove_prefix(1);
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, value);
  return ec == std::errc() && ptr == end && !token.empty();
}

[[noreturn]] void fail_line(std::size_t line, const std::string& what) {
  throw MeshReadError("line " + std::to_string(line) + ": " + what);
}

void check_scale(double scale) {
  if (!std::isfinite(scale) || !(scale > 0.0)) {
    throw MeshReadError("scale must be positive and finite, got " + std::to_string(scale));
  }
}

// Adds a vertex to a soup; indices are 32-bit.
void push_vertex(TriangleMesh& soup, const Vec3& p) {
  if (soup.vertices_m.size() >= kNone) throw MeshReadError("more than 2^32 - 1 vertices");
  soup.vertices_m.push_back(p);
}

// ---------------------------------------------------------------------------------------------
// ASCII STL (StereoLithography Interface Specification, 1989, section "ASCII format").

struct Token {
  std::string_view text;  // empty at the end of the input
  std::size_t line = 1;   // 1-based line of the token (of the end of input when empty)
};

// Whitespace-separated tokens with their line numbers.
class TextCursor {
 public:
  explicit TextCursor(std::string_view text) : text_(text) {}

  Token next() {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    const std::size_t begin = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    return {text_.substr(begin, pos_ - begin), line_};
  }

  Token peek() const {
    TextCursor copy = *this;
    return copy.next();
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
};

void expect_keyword(TextCursor& cursor, std::string_view keyword) {
  const Token t = cursor.next();
  const std::string expected = "expected '" + std::string(keyword) + "'";
  if (t.text.empty()) fail_line(t.line, "unexpected end of file, " + expected);
  if (!iequals(t.text, keyword)) fail_line(t.line, expected + ", found '" + shown(t.text) + "'");
}

double read_number(TextCursor& cursor, const char* what) {
  const Token t = cursor.next();
  if (t.text.empty()) fail_line(t.line, std::string("unexpected end of file, expected ") + what);
  double value = 0.0;
  if (!parse_double(t.text, value))
    fail_line(t.line, std::string("expected ") + what + ", found '" + shown(t.text) + "'");
  return value;
}

// "vertex x y z" (the keyword already read): the point × scale, which must be finite.
Vec3 read_stl_vertex(TextCursor& cursor, double scale) {
  Vec3 p;
  static constexpr const char* kAxis[3] = {"a number (vertex x)", "a number (vertex y)", "a number (vertex z)"};
  for (int k = 0; k < 3; ++k) {
    const std::size_t line = cursor.peek().line;
    p[k] = read_number(cursor, kAxis[k]) * scale;
    if (!std::isfinite(p[k])) fail_line(line, "non-finite vertex coordinate");
  }
  return p;
}

bool is_stl_structure_keyword(std::string_view t) {
  return iequals(t, "facet") || iequals(t, "endsolid") || iequals(t, "solid");
}

// The name after "solid" / "endsolid": the tokens on the keyword's line, up to a keyword.
void skip_solid_name(TextCursor& cursor, std::size_t keyword_line) {
  for (Token t = cursor.peek(); !t.text.empty() && t.line == keyword_line && !is_stl_structure_keyword(t.text);
       t = cursor.peek()) {
    cursor.next();
  }
}

// "normal nx ny nz outer loop vertex ×3 endloop endfacet" ("facet" already read). The normal is
// read (it must be three numbers) and ignored.
void read_facet(TextCursor& cursor, double scale, TriangleMesh& soup) {
  expect_keyword(cursor, "normal");
  for (int k = 0; k < 3; ++k) read_number(cursor, "a number (facet normal)");
  expect_keyword(cursor, "outer");
  expect_keyword(cursor, "loop");
  std::array<std::uint32_t, 3> tri{};
  for (std::uint32_t& index : tri) {
    expect_keyword(cursor, "vertex");
    index = static_cast<std::uint32_t>(soup.vertices_m.size());
    push_vertex(soup, read_stl_vertex(cursor, scale));
  }
  expect_keyword(cursor, "endloop");
  expect_keyword(cursor, "endfacet");
  soup.triangles.push_back(tri);
}

// One solid, after its "solid" keyword, up to and including "endsolid [name]".
void read_solid(TextCursor& cursor, std::size_t solid_line, double scale, TriangleMesh& soup) {
  skip_solid_name(cursor, solid_line);
  for (;;) {
    const Token t = cursor.next();
    if (iequals(t.text, "facet")) {
      read_facet(cursor, scale, soup);
    } else if (iequals(t.text, "endsolid")) {
      skip_solid_name(cursor, t.line);
      return;
    } else if (t.text.empty()) {
      fail_line(t.line, "unexpected end of file, expected 'facet' or 'endsolid'");
    } else {
      fail_line(t.line, "expected 'facet' or 'endsolid', found '" + shown(t.text) + "'");
    }
  }
}

TriangleMesh parse_ascii_stl(std::string_view text, double scale) {
  TriangleMesh soup;
  TextCursor cursor(text);
  Token t = cursor.next();
  if (t.text.empty()) fail_line(t.line, "empty file, expected 'solid'");
  do {
    if (!iequals(t.text, "solid")) fail_line(t.line, "expected 'solid', found '" + shown(t.text) + "'");
    read_solid(cursor, t.line, scale, soup);
    t = cursor.next();
  } while (!t.text.empty());
  return soup;
}

// ---------------------------------------------------------------------------------------------
// Binary STL (StereoLithography Interface Specification, 1989, section "Binary format"): all
// numbers little-endian, floats IEEE 754 single precision.

constexpr std::size_t kStlHeaderBytes = 84;  // 80-byte header + uint32 triangle count
constexpr std::size_t kStlTriangleBytes = 50;

std::uint32_t read_u32_le(std::string_view bytes, std::size_t offset) {
  unsigned char b[4];
  std::memcpy(b, bytes.data() + offset, 4);
  return static_cast<std::uint32_t>(b[0]) | (static_cast<std::uint32_t>(b[1]) << 8) |
         (static_cast<std::uint32_t>(b[2]) << 16) | (static_cast<std::uint32_t>(b[3]) << 24);
}

float read_f32_le(std::string_view bytes, std::size_t offset) {
  return std::bit_cast<float>(read_u32_le(bytes, offset));
}

// The byte count a binary STL with the count stored in its header has (0 when under 84 bytes).
std::uint64_t binary_stl_size(std::string_view bytes) {
  if (bytes.size() < kStlHeaderBytes) return 0;
  return kStlHeaderBytes + kStlTriangleBytes * static_cast<std::uint64_t>(read_u32_le(bytes, 80));
}

void check_binary_stl_size(std::string_view bytes) {
  if (bytes.size() < kStlHeaderBytes) {
    throw MeshReadError("binary STL: " + std::to_string(bytes.size()) +
                        " bytes, shorter than the 84-byte header with the triangle count");
  }
  const std::uint64_t needed = binary_stl_size(bytes);
  if (bytes.size() < needed) {
    const std::size_t incomplete = (bytes.size() - kStlHeaderBytes) / kStlTriangleBytes;
    throw MeshReadError("binary STL truncated: the header declares " + std::to_string(read_u32_le(bytes, 80)) +
                        " triangles (" + std::to_string(needed) + " bytes) but the file has " +
                        std::to_string(bytes.size()) + " bytes; triangle " + std::to_string(incomplete) +
                        " is incomplete (byte offset " +
                        std::to_string(kStlHeaderBytes + kStlTriangleBytes * incomplete) + ")");
  }
}

TriangleMesh parse_binary_stl(std::string_view bytes, double scale) {
  check_binary_stl_size(bytes);
  const std::size_t count = read_u32_le(bytes, 80);
  TriangleMesh soup;
  soup.vertices_m.reserve(3 * count);
  soup.triangles.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t offset = kStlHeaderBytes + kStlTriangleBytes * k;
    std::array<std::uint32_t, 3> tri{};
    for (std::size_t v = 0; v < 3; ++v) {
      Vec3 p;
      for (std::size_t a = 0; a < 3; ++a) {
        const std::size_t at = offset + 12 + 12 * v + 4 * a;  // after the 12-byte normal
        p[a] = static_cast<double>(read_f32_le(bytes, at)) * scale;
        if (!std::isfinite(p[a])) {
          throw MeshReadError("triangle " + std::to_string(k) + ": non-finite vertex coordinate (byte offset " +
                              std::to_string(at) + ")");
        }
      }
      tri[v] = static_cast<std::uint32_t>(soup.vertices_m.size());
      push_vertex(soup, p);
    }
    soup.triangles.push_back(tri);
  }
  return soup;
}

// ---------------------------------------------------------------------------------------------
// Telling binary from ASCII STL.

// Starts (after whitespace) with the keyword "solid", any case.
bool starts_with_solid(std::string_view bytes) {
  std::size_t k = 0;
  while (k < bytes.size() && is_space(bytes[k])) ++k;
  if (bytes.size() - k < 5 || !iequals(bytes.substr(k, 5), "solid")) return false;
  return bytes.size() - k == 5 || is_space(bytes[k + 5]);
}

// No control byte other than whitespace: an ASCII STL. Binary floats and counts almost always
// hold a zero or another control byte.
bool is_text(std::string_view bytes) {
  return std::none_of(bytes.begin(), bytes.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return (u < 0x20 && !is_space(c)) || u == 0x7f;
  });
}

TriangleMesh read_stl_soup(std::string_view bytes, double scale) {
  if (bytes.size() >= kStlHeaderBytes && bytes.size() == binary_stl_size(bytes)) return parse_binary_stl(bytes, scale);
  const bool text = is_text(bytes);
  if (!text && !starts_with_solid(bytes)) return parse_binary_stl(bytes, scale);
  std::string ascii_error;
  try {
    return parse_ascii_stl(bytes, scale);
  } catch (const MeshReadError& e) {
    if (text) throw;  // text that is not valid ASCII STL: the ASCII error says where
    ascii_error = e.what();
  }
  try {
    return parse_binary_stl(bytes, scale);  // a binary header that starts with "solid"
  } catch (const MeshReadError& e) {
    throw MeshReadError(std::string(e.what()) + "; read as ASCII STL: " + ascii_error);
  }
}

// ---------------------------------------------------------------------------------------------
// Wavefront OBJ (Advanced Visualizer manual, Appendix B1: "v" vertex and "f" face records).

// The whitespace-separated tokens of one line (into `tokens`), its comment ('#' to the end) removed.
void line_tokens(std::string_view line, std::vector<std::string_view>& tokens) {
  line = line.substr(0, line.find('#'));
  tokens.clear();
  std::size_t k = 0;
  while (k < line.size()) {
    while (k < line.size() && is_space(line[k])) ++k;
    const std::size_t begin = k;
    while (k < line.size() && !is_space(line[k])) ++k;
    if (k > begin) tokens.push_back(line.substr(begin, k - begin));
  }
}

// "v x y z [w | r g b ...]": x y z × scale; further tokens must be numbers and are ignored.
void read_obj_vertex(const std::vector<std::string_view>& tokens, std::size_t line, double scale, TriangleMesh& soup) {
  static constexpr const char* kAxis[3] = {"x", "y", "z"};
  Vec3 p;
  for (std::size_t a = 0; a < 3; ++a) {
    if (tokens.size() <= a + 1) fail_line(line, std::string("vertex: missing ") + kAxis[a] + " coordinate");
    double value = 0.0;
    if (!parse_double(tokens[a + 1], value)) {
      fail_line(line,
                std::string("vertex: expected a number for ") + kAxis[a] + ", found '" + shown(tokens[a + 1]) + "'");
    }
    p[a] = value * scale;
    if (!std::isfinite(p[a])) fail_line(line, std::string("vertex: non-finite ") + kAxis[a] + " coordinate");
  }
  for (std::size_t k = 4; k < tokens.size(); ++k) {
    double ignored = 0.0;
    if (!parse_double(tokens[k], ignored))
      fail_line(line, "vertex: expected a number, found '" + shown(tokens[k]) + "'");
  }
  push_vertex(soup, p);
}

// A positive index that refers past the vertices read so far: checked at the end of the file.
struct ForwardReference {
  std::size_t line;
  std::int64_t index;  // 1-based
};

// One vertex reference of an "f" record ("i", "i/t", "i//n", "i/t/n") as a 0-based index.
std::uint32_t read_obj_reference(std::string_view token, std::size_t line, std::size_t vertex_count,
                                 std::vector<ForwardReference>& forward) {
  const std::string_view number = token.substr(0, token.find('/'));
  std::int64_t index = 0;
  const char* end = number.data() + number.size();
  const auto [ptr, ec] = std::from_chars(number.data(), end, index);
  if (number.empty() || ec != std::errc() || ptr != end) {
    fail_line(line, "face: bad vertex reference '" + shown(token) + "'");
  }
  const auto out_of_range = [&] {
    fail_line(line, "face: vertex index " + std::to_string(index) + " out of range (" + std::to_string(vertex_count) +
                        " vertices defined before this line)");
  };
  if (index == 0) fail_line(line, "face: vertex index 0 is invalid (OBJ indices start at 1)");
  if (index < 0) {
    if (index < -static_cast<std::int64_t>(vertex_count)) out_of_range();
    return static_cast<std::uint32_t>(static_cast<std::int64_t>(vertex_count) + index);
  }
  if (index > static_cast<std::int64_t>(kNone)) out_of_range();
  if (index > static_cast<std::int64_t>(vertex_count)) forward.push_back({line, index});
  return static_cast<std::uint32_t>(index - 1);
}

// "f r1 r2 r3 ...": the fan (r1, rk, rk+1).
void read_obj_face(const std::vector<std::string_view>& tokens, std::size_t line, TriangleMesh& soup,
                   std::vector<ForwardReference>& forward) {
  if (tokens.size() < 4) fail_line(line, "face: needs at least 3 vertices, has " + std::to_string(tokens.size() - 1));
  std::vector<std::uint32_t> polygon;
  polygon.reserve(tokens.size() - 1);
  for (std::size_t k = 1; k < tokens.size(); ++k) {
    polygon.push_back(read_obj_reference(tokens[k], line, soup.vertices_m.size(), forward));
  }
  for (std::size_t k = 1; k + 1 < polygon.size(); ++k)
    soup.triangles.push_back({polygon[0], polygon[k], polygon[k + 1]});
}

void check_forward_references(const std::vector<ForwardReference>& forward, std::size_t vertex_count) {
  for (const ForwardReference& f : forward) {
    if (f.index > static_cast<std::int64_t>(vertex_count)) {
      fail_line(f.line, "face: vertex index " + std::to_string(f.index) + " out of range (the file defines " +
                            std::to_string(vertex_count) + " vertices)");
    }
  }
}

TriangleMesh read_obj_soup(std::string_view text, double scale) {
  TriangleMesh soup;
  std::vector<ForwardReference> forward;
  std::vector<std::string_view> tokens;
  std::size_t line = 0;
  std::size_t begin = 0;
  while (begin < text.size()) {
    const std::size_t end = std::min(text.find('\n', begin), text.size());
    ++line;
    line_tokens(text.substr(begin, end - begin), tokens);
    begin = end + 1;
    if (tokens.empty()) continue;
    if (tokens[0] == "v") {
      read_obj_vertex(tokens, line, scale, soup);
    } else if (tokens[0] == "f") {
      read_obj_face(tokens, line, soup, forward);
    }  // vt, vn, o, g, s, usemtl, mtllib, l, p, ...: not needed for a wall
  }
  check_forward_references(forward, soup.vertices_m.size());
  return soup;
}

// ---------------------------------------------------------------------------------------------
// Welding (see weld_mesh in the header for the rule).

struct CellKey {
  std::int64_t x, y, z;
  bool operator==(const CellKey&) const = default;
};

struct CellKeyHash {
  std::size_t operator()(const CellKey& k) const {
    std::uint64_t h = static_cast<std::uint64_t>(k.x) * 0x9E3779B97F4A7C15ull;
    h ^= static_cast<std::uint64_t>(k.y) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
    h ^= static_cast<std::uint64_t>(k.z) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

// Merges points within `tolerance` (every coordinate) of an earlier kept point.
class VertexWelder {
 public:
  VertexWelder(const Vec3& lo, double tolerance, std::size_t expected)
      : lo_(lo), tolerance_(tolerance), inverse_cell_(tolerance > 0.0 ? 0.5 / tolerance : 0.0) {
    head_.reserve(expected);
    kept_.reserve(expected);
    next_.reserve(expected);
  }

  // The index of the kept point p welds to (a new one when none is within tolerance).
  std::uint32_t add(const Vec3& p) {
    std::array<std::int64_t, 3> key{};
    std::array<std::int64_t, 3> side{};
    for (int a = 0; a < 3; ++a) {
      const double q = (p[a] - lo_[a]) * inverse_cell_;
      const double cell = std::floor(q);
      key[a] = static_cast<std::int64_t>(cell);
      side[a] = (q - cell < 0.5) ? -1 : 1;  // the neighbour on the side of the nearer cell face
    }
    std::uint32_t best = kNone;
    for (int corner = 0; corner < 8; ++corner) {
      const CellKey k{key[0] + ((corner & 1) ? side[0] : 0), key[1] + ((corner & 2) ? side[1] : 0),
                      key[2] + ((corner & 4) ? side[2] : 0)};
      const auto it = head_.find(k);
      if (it == head_.end()) continue;
      for (std::uint32_t i = it->second; i != kNone; i = next_[i]) {
        if (i < best && (kept_[i] - p).cwiseAbs().maxCoeff() <= tolerance_) best = i;
      }
    }
    if (best != kNone) return best;
    const auto index = static_cast<std::uint32_t>(kept_.size());
    kept_.push_back(p);
    auto [it, inserted] = head_.try_emplace(CellKey{key[0], key[1], key[2]}, kNone);
    next_.push_back(it->second);
    it->second = index;
    return index;
  }

  std::vector<Vec3>& kept() { return kept_; }

 private:
  Vec3 lo_;
  double tolerance_;
  double inverse_cell_;  // 1 / (2 tolerance); 0 when the tolerance is 0 (every point in one cell)
  std::unordered_map<CellKey, std::uint32_t, CellKeyHash> head_;  // cell -> last kept point in it
  std::vector<Vec3> kept_;
  std::vector<std::uint32_t> next_;  // kept point -> previous kept point of its cell
};

// Which vertices the triangles use (an index out of range is an error).
std::vector<bool> referenced_vertices(const TriangleMesh& soup) {
  std::vector<bool> used(soup.vertices_m.size(), false);
  for (std::size_t t = 0; t < soup.triangles.size(); ++t) {
    for (const std::uint32_t i : soup.triangles[t]) {
      if (i >= used.size()) {
        throw MeshReadError("triangle " + std::to_string(t) + ": vertex index " + std::to_string(i) +
                            " out of range (" + std::to_string(used.size()) + " vertices)");
      }
      used[i] = true;
    }
  }
  return used;
}

// Two equal indices, or |(b-a)x(c-a)| <= 1e-14 d² (d: the bounding-box diagonal).
bool is_degenerate(const std::vector<Vec3>& v, const std::array<std::uint32_t, 3>& t, double diagonal) {
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return true;
  const double twice_area = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).norm();
  return twice_area <= 1e-14 * diagonal * diagonal;
}

// Removes the vertices no triangle uses; the others keep their order.
void drop_unused_vertices(TriangleMesh& mesh) {
  std::vector<std::uint32_t> renumber(mesh.vertices_m.size(), kNone);
  for (const auto& t : mesh.triangles) {
    for (const std::uint32_t i : t) renumber[i] = 0;
  }
  std::size_t kept = 0;
  for (std::size_t i = 0; i < mesh.vertices_m.size(); ++i) {
    if (renumber[i] == kNone) continue;
    renumber[i] = static_cast<std::uint32_t>(kept);
    mesh.vertices_m[kept++] = mesh.vertices_m[i];
  }
  mesh.vertices_m.resize(kept);
  for (auto& t : mesh.triangles) {
    for (std::uint32_t& i : t) i = renumber[i];
  }
}

// weld_mesh, and a mesh with no triangle left is an error.
TriangleMesh finish(const TriangleMesh& soup, std::size_t* dropped_degenerate) {
  std::size_t dropped = 0;
  TriangleMesh mesh = weld_mesh(soup, &dropped);
  if (mesh.triangles.empty()) {
    throw MeshReadError(soup.triangles.empty() ? std::string("no triangles")
                                               : "no triangles: all " + std::to_string(dropped) + " are degenerate");
  }
  if (dropped_degenerate != nullptr) *dropped_degenerate = dropped;
  return mesh;
}

}  // namespace

TriangleMesh weld_mesh(const TriangleMesh& soup, std::size_t* dropped_degenerate) {
  const std::vector<bool> used = referenced_vertices(soup);
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  for (std::size_t i = 0; i < used.size(); ++i) {
    if (!used[i]) continue;
    lo = lo.cwiseMin(soup.vertices_m[i]);
    hi = hi.cwiseMax(soup.vertices_m[i]);
  }
  const double diagonal = soup.triangles.empty() ? 0.0 : (hi - lo).norm();
  VertexWelder welder(lo, 1e-9 * diagonal, soup.vertices_m.size());
  std::vector<std::uint32_t> welded(soup.vertices_m.size(), kNone);
  for (std::size_t i = 0; i < used.size(); ++i) {
    if (used[i]) welded[i] = welder.add(soup.vertices_m[i]);
  }
  TriangleMesh mesh;
  mesh.vertices_m = std::move(welder.kept());
  std::size_t dropped = 0;
  for (const auto& t : soup.triangles) {
    const std::array<std::uint32_t, 3> w{welded[t[0]], welded[t[1]], welded[t[2]]};
    if (is_degenerate(mesh.vertices_m, w, diagonal)) {
      ++dropped;
    } else {
      mesh.triangles.push_back(w);
    }
  }
  drop_unused_vertices(mesh);
  if (dropped_degenerate != nullptr) *dropped_degenerate = dropped;
  return mesh;
}

TriangleMesh parse_stl(std::string_view bytes, double scale, std::size_t* dropped_degenerate) {
  check_scale(scale);
  return finish(read_stl_soup(bytes, scale), dropped_degenerate);
}

TriangleMesh parse_obj(std::string_view text, double scale, std::size_t* dropped_degenerate) {
  check_scale(scale);
  return finish(read_obj_soup(text, scale), dropped_degenerate);
}

namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = lower(c);
  return ext;
}

std::string read_file_bytes(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw MeshReadError(path + ": cannot open mesh file (a directory)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MeshReadError(path + ": cannot open mesh file");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw MeshReadError(path + ": read error");
  return bytes;
}

}  // namespace

MeshFile read_mesh_file_with_crs(const std::string& path, double scale, std::size_t* dropped_degenerate) {
  const std::string ext = lower_extension(path);
  if (ext != ".stl" && ext != ".obj" && ext != ".asc" && ext != ".tif" && ext != ".tiff") {
    const std::string what = ext.empty() ? "no extension" : "'" + ext + "'";
    throw MeshReadError(path + ": unsupported mesh format (" + what +
                        "; expected .stl, .obj, or a heightmap: .asc, ESRI ASCII, or .tif, GeoTIFF)");
  }
  const std::string bytes = read_file_bytes(path);
  try {
    if (ext == ".asc") return {parse_esri_ascii_terrain(bytes, scale), std::nullopt};
    if (ext == ".tif" || ext == ".tiff") {
      GeoTiffTerrain terrain = parse_geotiff_terrain(bytes, scale);
      return {std::move(terrain.mesh), terrain.epsg};
    }
    return {ext == ".stl" ? parse_stl(bytes, scale, dropped_degenerate) : parse_obj(bytes, scale, dropped_degenerate),
            std::nullopt};
  } catch (const MeshReadError& e) {
    throw MeshReadError(path + ": " + e.what());
  }
}

TriangleMesh read_mesh_file(const std::string& path, double scale, std::size_t* dropped_degenerate) {
  return read_mesh_file_with_crs(path, scale, dropped_degenerate).mesh;
}

}  // namespace scree
