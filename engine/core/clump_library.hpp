#pragma once
// What a clump (a grain of rigidly joined, overlapping spheres; bodies/clump_shape.hpp) is made
// of, without the DEM kernel: the library of named shapes and the check that spheres make one
// body. Shared by the job-spec reader (the client checks specs too) and the engine.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/field_error.hpp"

namespace scree {

struct ClumpSphere {
  std::array<double, 3> center_m{0.0, 0.0, 0.0};  // in the clump's own frame (m)
  double radius_m = 0.0;                          // (m)
  bool operator==(const ClumpSphere&) const = default;
};

// Members must overlap another by at least this fraction of the smaller radius to be joined.
constexpr double kMinClumpOverlapFraction = 0.05;

// Problems of a list of spheres, at pointer_prefix + "/spheres/<k>/...": none, a radius not finite
// and > 0, a centre not finite, or members that do not make one body (each must be joined to the
// rest through overlaps of at least kMinClumpOverlapFraction of the smaller radius).
FieldErrors validate_clump_spheres(const std::vector<ClumpSphere>& spheres, const std::string& pointer_prefix);

// The library of shapes, of unit member radius:
//   "sphere"      one sphere
//   "elongated"   two spheres, centres one radius apart (length : width 3 : 2)
//   "rod"         three spheres in a row, centres one radius apart (2 : 1)
//   "flat"        three spheres on a triangle of circumradius 0.8 radii (a thick disc)
//   "angular"     four spheres on a regular tetrahedron of circumradius 0.8 radii
const std::vector<std::string>& clump_library_names();
std::optional<std::vector<ClumpSphere>> clump_library_spheres(std::string_view name);
// "sphere, elongated, ..." for messages.
std::string clump_library_list();

}  // namespace scree
