#include "bodies/clump_shape.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

#include <Eigen/Eigenvalues>

namespace scree {

namespace {

// The smallest golden-section minimum of a convex function on [lo, hi] (40 reductions: 1e-8 of
// the interval).
double golden_minimum(double lo, double hi, const std::function<double(double)>& f, double* arg = nullptr) {
  const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
  double a = lo, b = hi;
  double c = b - ratio * (b - a), d = a + ratio * (b - a);
  double fc = f(c), fd = f(d);
  for (int it = 0; it < 40; ++it) {
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - ratio * (b - a);
      fc = f(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + ratio * (b - a);
      fd = f(d);
    }
  }
  if (arg) *arg = 0.5 * (a + b);
  return std::min(fc, fd);
}

// Radius of the smallest circle enclosing the discs (centre p_k, radius r_k): the minimum of the
// convex function max_k |c - p_k| + r_k, by nested golden sections over the discs' bounding box.
double enclosing_circle_radius_m(const std::vector<Eigen::Vector2d>& p, const std::vector<double>& r) {
  Eigen::Vector2d lo = p[0], hi = p[0];
  for (const auto& q : p) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  auto reach = [&](double x, double y) {
    double m = 0.0;
    for (std::size_t k = 0; k < p.size(); ++k) m = std::max(m, std::hypot(x - p[k].x(), y - p[k].y()) + r[k]);
    return m;
  };
  return golden_minimum(
      lo.x(), hi.x(), [&](double x) { return golden_minimum(lo.y(), hi.y(), [&](double y) { return reach(x, y); }); });
}

// The enclosing radius of the outline seen along the direction of polar angle theta, azimuth phi.
double outline_radius_m(const ClumpShape& s, double theta, double phi) {
  const Vec3 d(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
  const Vec3 helper = std::abs(d.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 u = d.cross(helper).normalized();
  const Vec3 w = d.cross(u);
  std::vector<Eigen::Vector2d> p;
  for (const Vec3& c : s.center_m) p.emplace_back(c.dot(u), c.dot(w));
  return enclosing_circle_radius_m(p, s.radius_m);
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
  std::vector<ClumpSphere> spheres;
  for (std::size_t k = 0; k < s.size(); ++k)
    spheres.push_back({{s.center_m[k].x(), s.center_m[k].y(), s.center_m[k].z()}, s.radius_m[k]});
  return validate_clump_spheres(spheres, prefix);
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
  Vec3 lo = s.center_m[0], hi = s.center_m[0];
  for (std::size_t k = 0; k < s.size(); ++k) {
    lo = lo.cwiseMin(s.center_m[k] - Vec3::Constant(s.radius_m[k]));
    hi = hi.cwiseMax(s.center_m[k] + Vec3::Constant(s.radius_m[k]));
  }
  const int n = std::max(grid_cells, 8);
  const double hy = (hi.y() - lo.y()) / n, hz = (hi.z() - lo.z()) / n;
  const double area = hy * hz;
  // Sums over the union of: 1, x, y, z, x^2, y^2, z^2, xy, xz, yz (times the cell area).
  double v = 0, sx = 0, sy = 0, sz = 0, sxx = 0, syy = 0, szz = 0, sxy = 0, sxz = 0, syz = 0;
  std::vector<std::pair<double, double>> chords;
  chords.reserve(s.size());
  for (int iy = 0; iy < n; ++iy) {
    const double y = lo.y() + (iy + 0.5) * hy;
    for (int iz = 0; iz < n; ++iz) {
      const double z = lo.z() + (iz + 0.5) * hz;
      chords.clear();
      for (std::size_t k = 0; k < s.size(); ++k) {
        const double dy = y - s.center_m[k].y(), dz = z - s.center_m[k].z();
        const double h2 = s.radius_m[k] * s.radius_m[k] - dy * dy - dz * dz;
        if (h2 <= 0.0) continue;
        const double h = std::sqrt(h2);
        chords.emplace_back(s.center_m[k].x() - h, s.center_m[k].x() + h);
      }
      if (chords.empty()) continue;
      std::sort(chords.begin(), chords.end());
      // The union of the chords, interval by interval: the integrals of 1, x, x^2 exactly.
      double length = 0, first = 0, second = 0;
      double a = chords[0].first, b = chords[0].second;
      auto close_interval = [&] {
        length += b - a;
        first += 0.5 * (b * b - a * a);
        second += (b * b * b - a * a * a) / 3.0;
      };
      for (std::size_t c = 1; c < chords.size(); ++c) {
        if (chords[c].first > b) {
          close_interval();
          a = chords[c].first;
          b = chords[c].second;
        } else {
          b = std::max(b, chords[c].second);
        }
      }
      close_interval();
      v += area * length;
      sx += area * first;
      sy += area * y * length;
      sz += area * z * length;
      sxx += area * second;
      syy += area * y * y * length;
      szz += area * z * z * length;
      sxy += area * y * first;
      sxz += area * z * first;
      syz += area * y * z * length;
    }
  }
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
  if (s.size() == 1) return 2.0 * s.radius_m[0];
  // Coarse: directions on a Fibonacci lattice of the half sphere (d and -d see the same outline);
  // then a pattern search from the best of them, down to 1e-7 rad.
  constexpr int kDirections = 400;
  double best = std::numeric_limits<double>::infinity(), best_theta = 0.0, best_phi = 0.0;
  for (int k = 0; k < kDirections; ++k) {
    const double cos_theta = 1.0 - (k + 0.5) / kDirections;
    const double theta = std::acos(cos_theta);
    const double phi = std::fmod(k * std::numbers::pi * (3.0 - std::sqrt(5.0)), 2.0 * std::numbers::pi);
    const double r = outline_radius_m(s, theta, phi);
    if (r < best) {
      best = r;
      best_theta = theta;
      best_phi = phi;
    }
  }
  for (double step = 0.1; step > 1e-7;) {
    bool improved = false;
    for (const auto& [dt, dp] : {std::pair{step, 0.0}, {-step, 0.0}, {0.0, step}, {0.0, -step}}) {
      const double r = outline_radius_m(s, best_theta + dt, best_phi + dp);
      if (r < best) {
        best = r;
        best_theta += dt;
        best_phi += dp;
        improved = true;
      }
    }
    if (!improved) step *= 0.5;
  }
  return 2.0 * best;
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
