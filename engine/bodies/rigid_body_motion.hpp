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

// Advances the orientation by dt_s of torque-free rotation at angular momentum L (DLM splitting).
inline void rotate_free_rigid_body(Quaternion& orientation, const Vec3& angular_momentum_kg_m2_s,
                                   const Vec3& principal_inertia_kg_m2, double dt_s) {
  auto about_axis = [&](int axis, double h_s) {
    const Vec3 body = orientation.conjugate() * angular_momentum_kg_m2_s;
    const double angle_rad = h_s * body[axis] / principal_inertia_kg_m2[axis];
    orientation = orientation * Quaternion(Eigen::AngleAxisd(angle_rad, Vec3::Unit(axis)));
  };
  about_axis(0, 0.5 * dt_s);
  about_axis(1, 0.5 * dt_s);
  about_axis(2, dt_s);
  about_axis(1, 0.5 * dt_s);
  about_axis(0, 0.5 * dt_s);
  orientation.normalize();
}

}  // namespace scree
