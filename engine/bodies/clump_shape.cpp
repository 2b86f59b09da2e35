#include "bodies/clump_shape.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Eigenvalues>

#include "core/clump_geometry.hpp"

namespace scree {

namespace {

std::vector<ClumpSphere> spheres_of(const ClumpShape& s) {
  std::vector<ClumpSphere> spheres;
  for (std::size_t k = 0; k < s.size(); ++k)
    spheres.push_back({{s.center_m[k].x(), s.center_m[k].y(), s.center_m[k].z()}, s.radius_m[k]});
  return spheres;
}

}  // namespace

ClumpShape clump_shape_of(const std::vector<ClumpSphere>& spheres) {
  ClumpShape s;
  for (const ClumpSphere& m : spheres) {
    s.center_m.emplace_back(m.center_m[0], m.center_m[1], m.center_m[2]);
    s.radius_m.push_back(m.radius_m);
  }
  return s;
}

FieldErrors validate_clump_shape(const ClumpShape& s, const std::string& prefix) {
  if (s.center_m.size() != s.size()) return {{prefix + "/spheres", "every sphere needs a centre and a radius"}};
  return validate_clump_spheres(spheres_of(s), prefix);
}

ClumpMassProperties clump_mass_properties(const ClumpShape& s, int grid_cells) {
  throw_if_any(validate_clump_shape(s, ""));
  if (s.size() == 1) {  // a solid sphere: the closed forms
    ClumpMassProperties m;
    const double r = s.radius_m[0];
    m.volume_m3 = 4.0 / 3.0 * std::numbers::pi * r * r * r;
    m.center_of_mass_m = s.center_m[0];
    m.principal_moments_m5 = Vec3::Constant(0.4 * m.volume_m3 * r * r);
    m.member_offset_m = {Vec3::Zero()};
    return m;
  }
  const UnionMoments u = clump_union_moments(spheres_of(s), grid_cells);
  const double v = u.volume_m3, sx = u.first_m4[0], sy = u.first_m4[1], sz = u.first_m4[2];
  const double sxx = u.second_m5[0], syy = u.second_m5[1], szz = u.second_m5[2], sxy = u.second_m5[3],
               sxz = u.second_m5[4], syz = u.second_m5[5];
  ClumpMassProperties m;
  m.volume_m3 = v;
  const Vec3 c(sx / v, sy / v, sz / v);
  m.center_of_mass_m = c;
  // Second moments about the centre of mass (parallel-axis theorem), then the inertia tensor
  // per unit density (Goldstein, Classical Mechanics, 3rd ed., sec. 5.3).
  const double cxx = sxx - v * c.x() * c.x(), cyy = syy - v * c.y() * c.y(), czz = szz - v * c.z() * c.z();
  const double cxy = sxy - v * c.x() * c.y(), cxz = sxz - v * c.x() * c.z(), cyz = syz - v * c.y() * c.z();
  Eigen::Matrix3d inertia;
  inertia << cyy + czz, -cxy, -cxz, -cxy, cxx + czz, -cyz, -cxz, -cyz, cxx + cyy;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(inertia);
  m.principal_moments_m5 = eigen.eigenvalues();
  m.principal_axes = eigen.eigenvectors();
  if (m.principal_axes.determinant() < 0.0) m.principal_axes.col(2) *= -1.0;
  for (const Vec3& member : s.center_m) m.member_offset_m.push_back(m.principal_axes.transpose() * (member - c));
  return m;
}

double clump_sieve_diameter_m(const ClumpShape& s) {
  throw_if_any(validate_clump_shape(s, ""));
  return clump_sieve_diameter_m(spheres_of(s));
}

ClumpShape scaled_to_sieve_diameter(const ClumpShape& s, double sieve_diameter_m) {
  const double factor = sieve_diameter_m / clump_sieve_diameter_m(s);
  ClumpShape out = s;
  for (Vec3& c : out.center_m) c *= factor;
  for (double& r : out.radius_m) r *= factor;
  return out;
}

ClumpShape clump_library_shape(std::string_view name, const std::string& pointer) {
  const std::optional<std::vector<ClumpSphere>> spheres = clump_library_spheres(name);
  if (!spheres)
    throw InvalidInput(FieldErrors{
        {pointer, "names no clump shape '" + std::string(name) + "' (the library has: " + clump_library_list() + ")"}});
  return clump_shape_of(*spheres);
}

}  // namespace scree
