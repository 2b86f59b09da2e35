#include "core/clump_library.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace scree {

namespace {

double distance_m(const ClumpSphere& a, const ClumpSphere& b) {
  const double dx = a.center_m[0] - b.center_m[0], dy = a.center_m[1] - b.center_m[1],
               dz = a.center_m[2] - b.center_m[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

bool joined(const ClumpSphere& a, const ClumpSphere& b) {
  const double overlap_m = a.radius_m + b.radius_m - distance_m(a, b);
  return overlap_m >= kMinClumpOverlapFraction * std::min(a.radius_m, b.radius_m);
}

}  // namespace

FieldErrors validate_clump_spheres(const std::vector<ClumpSphere>& s, const std::string& prefix) {
  FieldErrors errors;
  const std::string list = prefix + "/spheres";
  if (s.empty()) {
    errors.push_back({list, "must list at least one sphere"});
    return errors;
  }
  for (std::size_t k = 0; k < s.size(); ++k) {
    const std::string at = list + "/" + std::to_string(k);
    if (!(s[k].radius_m > 0.0) || !std::isfinite(s[k].radius_m))
      errors.push_back({at + "/radius_m", "must be a finite number > 0 m"});
    if (!std::all_of(s[k].center_m.begin(), s[k].center_m.end(), [](double v) { return std::isfinite(v); }))
      errors.push_back({at + "/center_m", "must be three finite numbers (m)"});
  }
  if (!errors.empty()) return errors;
  // One body: every member reachable from the first through joined members.
  std::vector<std::uint8_t> reached(s.size(), 0);
  std::vector<std::size_t> todo{0};
  reached[0] = 1;
  while (!todo.empty()) {
    const std::size_t a = todo.back();
    todo.pop_back();
    for (std::size_t b = 0; b < s.size(); ++b)
      if (!reached[b] && joined(s[a], s[b])) {
        reached[b] = 1;
        todo.push_back(b);
      }
  }
  for (std::size_t k = 0; k < s.size(); ++k)
    if (!reached[k])
      errors.push_back({list + "/" + std::to_string(k),
                        "does not overlap the rest of the clump by at least 5 % of the smaller radius: the spheres "
                        "would not make one body"});
  return errors;
}

const std::vector<std::string>& clump_library_names() {
  static const std::vector<std::string> names{"sphere", "elongated", "rod", "flat", "angular"};
  return names;
}

std::string clump_library_list() {
  std::string list;
  for (const std::string& n : clump_library_names()) list += (list.empty() ? "" : ", ") + n;
  return list;
}

std::optional<std::vector<ClumpSphere>> clump_library_spheres(std::string_view name) {
  std::vector<ClumpSphere> s;
  auto add = [&](double x, double y, double z) { s.push_back({{x, y, z}, 1.0}); };
  if (name == "sphere") {
    add(0, 0, 0);
  } else if (name == "elongated") {
    add(-0.5, 0, 0);
    add(0.5, 0, 0);
  } else if (name == "rod") {
    add(-1, 0, 0);
    add(0, 0, 0);
    add(1, 0, 0);
  } else if (name == "flat") {
    for (int k = 0; k < 3; ++k) {
      const double a = 2.0 * std::numbers::pi * k / 3.0;
      add(0.8 * std::cos(a), 0.8 * std::sin(a), 0);
    }
  } else if (name == "angular") {
    // Vertices of a regular tetrahedron (alternate corners of a cube), circumradius 0.8.
    const double c = 0.8 / std::sqrt(3.0);
    add(c, c, c);
    add(c, -c, -c);
    add(-c, c, -c);
    add(-c, -c, c);
  } else {
    return std::nullopt;
  }
  return s;
}

}  // namespace scree
