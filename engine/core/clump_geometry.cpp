#include "core/clump_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <utility>

namespace scree {

namespace {

using Point2 = std::array<double, 2>;

// The minimum of a convex function on [lo, hi] by golden sections (40 reductions: 1e-8 of the interval).
double golden_minimum(double lo, double hi, const std::function<double(double)>& f) {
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
  return std::min(fc, fd);
}

// Radius of the smallest circle enclosing the discs (centre p_k, radius r_k).
double enclosing_circle_radius_m(const std::vector<Point2>& p, const std::vector<double>& r) {
  Point2 lo = p[0], hi = p[0];
  for (const Point2& q : p)
    for (int k = 0; k < 2; ++k) lo[k] = std::min(lo[k], q[k]), hi[k] = std::max(hi[k], q[k]);
  auto reach = [&](double x, double y) {
    double m = 0.0;
    for (std::size_t k = 0; k < p.size(); ++k) m = std::max(m, std::hypot(x - p[k][0], y - p[k][1]) + r[k]);
    return m;
  };
  return golden_minimum(lo[0], hi[0],
                        [&](double x) { return golden_minimum(lo[1], hi[1], [&](double y) { return reach(x, y); }); });
}

using Point3 = std::array<double, 3>;
Point3 cross(const Point3& a, const Point3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Point3& a, const Point3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// The enclosing radius of the outline seen along the direction of polar angle theta, azimuth phi.
double outline_radius_m(const std::vector<ClumpSphere>& s, double theta, double phi) {
  const Point3 d{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
  const Point3 helper = std::abs(d[0]) < 0.9 ? Point3{1, 0, 0} : Point3{0, 1, 0};
  Point3 u = cross(d, helper);
  const double norm = std::sqrt(dot(u, u));
  for (double& c : u) c /= norm;
  const Point3 w = cross(d, u);
  std::vector<Point2> p;
  std::vector<double> r;
  for (const ClumpSphere& m : s) {
    p.push_back({dot(m.center_m, u), dot(m.center_m, w)});
    r.push_back(m.radius_m);
  }
  return enclosing_circle_radius_m(p, r);
}

}  // namespace

UnionMoments clump_union_moments(const std::vector<ClumpSphere>& s, int grid_cells) {
  Point3 lo = s[0].center_m, hi = s[0].center_m;
  for (const ClumpSphere& m : s)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], m.center_m[k] - m.radius_m);
      hi[k] = std::max(hi[k], m.center_m[k] + m.radius_m);
    }
  const int n = std::max(grid_cells, 8);
  const double hy = (hi[1] - lo[1]) / n, hz = (hi[2] - lo[2]) / n;
  const double area = hy * hz;
  double v = 0, sx = 0, sy = 0, sz = 0, sxx = 0, syy = 0, szz = 0, sxy = 0, sxz = 0, syz = 0;
  std::vector<std::pair<double, double>> chords;
  chords.reserve(s.size());
  for (int iy = 0; iy < n; ++iy) {
    const double y = lo[1] + (iy + 0.5) * hy;
    for (int iz = 0; iz < n; ++iz) {
      const double z = lo[2] + (iz + 0.5) * hz;
      chords.clear();
      for (const ClumpSphere& m : s) {
        const double dy = y - m.center_m[1], dz = z - m.center_m[2];
        const double h2 = m.radius_m * m.radius_m - dy * dy - dz * dz;
        if (h2 <= 0.0) continue;
        const double h = std::sqrt(h2);
        chords.emplace_back(m.center_m[0] - h, m.center_m[0] + h);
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
  return {v, {sx, sy, sz}, {sxx, syy, szz, sxy, sxz, syz}};
}

double clump_sieve_diameter_m(const std::vector<ClumpSphere>& s) {
  if (s.size() == 1) return 2.0 * s[0].radius_m;
  // Coarse: directions on a Fibonacci lattice of the half sphere (d and -d see the same outline);
  // then a pattern search from the best of them.
  constexpr int kDirections = 400;
  double best = std::numeric_limits<double>::infinity(), best_theta = 0.0, best_phi = 0.0;
  for (int k = 0; k < kDirections; ++k) {
    const double theta = std::acos(1.0 - (k + 0.5) / kDirections);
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

ClumpSizeFactors clump_size_factors(const std::vector<ClumpSphere>& s) {
  ClumpSizeFactors f;
  f.spheres = s.size();
  const double sieve_m = clump_sieve_diameter_m(s);
  double smallest_m = s[0].radius_m;
  for (const ClumpSphere& m : s) smallest_m = std::min(smallest_m, m.radius_m);
  f.smallest_radius_per_sieve = smallest_m / sieve_m;
  f.volume_per_cubed_sieve =
      s.size() == 1 ? std::numbers::pi / 6.0 : clump_union_moments(s).volume_m3 / (sieve_m * sieve_m * sieve_m);
  return f;
}

}  // namespace scree
