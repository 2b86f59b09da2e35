#pragma once
// A grain made of a few rigidly joined, overlapping spheres (a "clump", or multisphere particle;
// Favier et al. 1999, Eng. Comput. 16, 467; Kruggel-Emden et al. 2008, Powder Technol. 188, 32):
// its members, the mass properties of their union (overlaps counted once), its sieve size, and a
// small library of shapes.
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "core/clump_library.hpp"
#include "core/field_error.hpp"
#include "core/vec3.hpp"

namespace scree {

struct ClumpShape {
  std::vector<Vec3> center_m;    // member centres in the shape's own frame (m)
  std::vector<double> radius_m;  // member radii (m)
  std::size_t size() const { return radius_m.size(); }
};

// The mass properties of the union of the members per unit density, in the principal frame.
struct ClumpMassProperties {
  double volume_m3 = 0.0;                // the union's volume (overlaps once)
  Vec3 center_of_mass_m = Vec3::Zero();  // in the shape's frame
  // Principal moments of the second moment of volume about the centre of mass (m^5), ascending;
  // times the density they are the principal moments of inertia (kg m^2).
  Vec3 principal_moments_m5 = Vec3::Zero();
  // Columns: the principal axes in the shape's frame (a proper rotation, det +1).
  Eigen::Matrix3d principal_axes = Eigen::Matrix3d::Identity();
  // The members' centres in the principal frame about the centre of mass (m): what a rigid body
  // carries (body-frame offsets).
  std::vector<Vec3> member_offset_m;
};

// The shape of a list of spheres (the job spec's form), and its problems (validate_clump_spheres).
ClumpShape clump_shape_of(const std::vector<ClumpSphere>& spheres);
FieldErrors validate_clump_shape(const ClumpShape& shape, const std::string& pointer_prefix);

// Volume, centre of mass and inertia of the union of the spheres: along every line x of a grid of
// grid_cells x grid_cells lines in (y, z) over the bounding box, the union of the members'
// chords is exact, so the integrals of 1, x and x^2 along it are too; only the (y, z) quadrature
// is approximate (midpoint rule: relative error ~ grid_cells^-1.5, 1e-4 at the default).
// Throws InvalidInput on a shape validate_clump_shape refuses.
ClumpMassProperties clump_mass_properties(const ClumpShape& shape, int grid_cells = 400);

// The sieve size: the diameter of the smallest circular hole the clump passes through (m) — the
// smallest, over the directions it may pass in, of the circle enclosing its outline projected
// across that direction. A sphere's is its diameter; two touching spheres pass end on (2 r).
double clump_sieve_diameter_m(const ClumpShape& shape);

// The shape scaled about its frame's origin so that its sieve size is sieve_diameter_m.
ClumpShape scaled_to_sieve_diameter(const ClumpShape& shape, double sieve_diameter_m);

// A shape of the library (core/clump_library.hpp), of unit member radius (scale it with
// scaled_to_sieve_diameter). Throws InvalidInput at pointer for another name (the message lists the names).
ClumpShape clump_library_shape(std::string_view name, const std::string& pointer);

}  // namespace scree
