#pragma once
// The motion of one rigid body between force evaluations: its angular velocity from its angular
// momentum, and its free rotation over a step.
//
// Free rotation by the symmetric splitting of Dullweber, Leimkuhler & McLachlan (1997), "Symplectic
// splitting methods for rigid body molecular dynamics", J. Chem. Phys. 107, 5840 — the scheme of
// the NO_SQUISH integrator (Miller et al. 2002, J. Chem. Phys. 116, 8649) that LAMMPS's fix
// rigid/nve uses: the free-rotor Hamiltonian sum_k pi_k^2 / (2 I_k) (pi: the angular momentum in
// the principal frame, I_k: the principal moments) is split by axis, each part is a rotation
// about one principal axis at the constant rate pi_k / I_k, solved exactly, and the parts are
// composed as R1(h/2) R2(h/2) R3(h) R2(h/2) R1(h/2). The space-frame angular momentum L is
// untouched by every part (only torques change it), so it is conserved exactly without torque;
// the scheme is symplectic and time-reversible, so the energy error stays bounded.
#include <cmath>

#include <Eigen/Geometry>

#include "core/vec3.hpp"

namespace scree {

using Quaternion = Eigen::Quaterniond;  // body (principal) frame -> world frame

// omega = R I^-1 R^T L (rad/s), L in kg m^2/s, principal moments in kg m^2.
inline Vec3 rigid_angular_velocity_rad_s(const Quaternion& orientation, const Vec3& angular_momentum_kg_m2_s,
                                         const Vec3& principal_inertia_kg_m2) {
  const Vec3 body = orientation.conjugate() * angular_momentum_kg_m2_s;
  return orientation * Vec3(body.cwiseQuotient(principal_inertia_kg_m2));
}

// cos and sin of a half angle x (rad). Below |x| = 0.01 (a body turning by less than 1.1 deg in a
// sub-step: every DEM step) the Taylor series to x^8 / x^9, whose first left-out term is below
// 1e-26: the same double as libm's to within rounding, at a fraction of its cost.
inline void half_angle_cos_sin(double x, double& c, double& s) {
  if (std::abs(x) < 0.01) {
    const double x2 = x * x;
    c = 1.0 + x2 * (-1.0 / 2.0 + x2 * (1.0 / 24.0 + x2 * (-1.0 / 720.0 + x2 * (1.0 / 40320.0))));
    s = x * (1.0 + x2 * (-1.0 / 6.0 + x2 * (1.0 / 120.0 + x2 * (-1.0 / 5040.0 + x2 * (1.0 / 362880.0)))));
  } else {
    c = std::cos(x);
    s = std::sin(x);
  }
}

// Advances the orientation by dt_s of torque-free rotation at angular momentum L (DLM splitting).
inline void rotate_free_rigid_body(Quaternion& orientation, const Vec3& angular_momentum_kg_m2_s,
                                   const Vec3& principal_inertia_kg_m2, double dt_s) {
  // One part: the rotation about body axis k by h pi_k / I_k, with pi_k = (R^T L)_k the k-th
  // column of R(q) dotted with L; composed on the right, q <- q (cos a/2, sin a/2 e_k).
  double w = orientation.w(), x = orientation.x(), y = orientation.y(), z = orientation.z();
  const Vec3& l = angular_momentum_kg_m2_s;
  auto about_axis = [&](int axis, double h_s) {
    double pi_k = 0.0;  // column `axis` of the rotation matrix of (w, x, y, z), dotted with L
    if (axis == 0)
      pi_k = (1 - 2 * (y * y + z * z)) * l.x() + 2 * (x * y + w * z) * l.y() + 2 * (x * z - w * y) * l.z();
    else if (axis == 1)
      pi_k = 2 * (x * y - w * z) * l.x() + (1 - 2 * (x * x + z * z)) * l.y() + 2 * (y * z + w * x) * l.z();
    else
      pi_k = 2 * (x * z + w * y) * l.x() + 2 * (y * z - w * x) * l.y() + (1 - 2 * (x * x + y * y)) * l.z();
    double c = 0.0, s = 0.0;
    half_angle_cos_sin(0.5 * h_s * pi_k / principal_inertia_kg_m2[axis], c, s);
    const double w0 = w, x0 = x, y0 = y, z0 = z;
    if (axis == 0) {
      w = w0 * c - x0 * s, x = x0 * c + w0 * s, y = y0 * c + z0 * s, z = z0 * c - y0 * s;
    } else if (axis == 1) {
      w = w0 * c - y0 * s, x = x0 * c - z0 * s, y = y0 * c + w0 * s, z = z0 * c + x0 * s;
    } else {
      w = w0 * c - z0 * s, x = x0 * c + y0 * s, y = y0 * c - x0 * s, z = z0 * c + w0 * s;
    }
  };
  about_axis(0, 0.5 * dt_s);
  about_axis(1, 0.5 * dt_s);
  about_axis(2, dt_s);
  about_axis(1, 0.5 * dt_s);
  about_axis(0, 0.5 * dt_s);
  const double norm = std::sqrt(w * w + x * x + y * y + z * z);
  orientation = Quaternion(w / norm, x / norm, y / norm, z / norm);
}

}  // namespace scree
