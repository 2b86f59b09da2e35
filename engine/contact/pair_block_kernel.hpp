#pragma once
// The particle-pair contact law over a block of touching contacts in structure-of-arrays form,
// written as simple loops over the block so that the compiler vectorises them (SSE2 two lanes,
// and an AVX2 four-lane clone chosen at run time where the CPU has it).
//
// The physics is exactly that of the per-contact reference functions, in the same order and with
// the same rounding: normal_hertz.hpp (Hertz + viscous damping), tangential_history.hpp
// (Mindlin spring with history, both Coulomb tests, both history frames), rolling_resistance.hpp
// (none, cdt, epsd, epsd2) and cohesion_sjkr.hpp. Those headers carry the formulas' sources; the
// wall contacts use them directly, and tests/engine/pair_block_kernel_test.cpp checks that this
// kernel gives bit for bit the same forces, torques and histories as they do, for every model.
// Vector lanes and the scalar tail run the same IEEE operations (no FMA: -ffp-contract=off), so
// the result does not depend on the CPU's vector width either.
#include <cstddef>
#include <cstdint>

#include "contact/rolling_resistance.hpp"
#include "contact/tangential_history.hpp"

namespace scree {

inline constexpr std::size_t kPairBlock = 64;

// One block of up to kPairBlock touching contacts i-j (i the owner). The caller fills the inputs
// of the first `count` entries and the stored history, and reads the outputs and the updated
// history after pair_block_forces().
struct PairBlock {
  std::size_t count = 0;
  // Inputs. Offset x_i - x_j (m) and its squared length (m^2).
  alignas(64) double dx[kPairBlock], dy[kPairBlock], dz[kPairBlock], dist2[kPairBlock];
  double radius_i_m[kPairBlock], radius_j_m[kPairBlock];
  double mass_i_kg[kPairBlock], mass_j_kg[kPairBlock];  // mass_j = 0 marks a fixed partner
  // v_i - v_j (m/s); spins of i and j (rad/s).
  double dvx[kPairBlock], dvy[kPairBlock], dvz[kPairBlock];
  double wix[kPairBlock], wiy[kPairBlock], wiz[kPairBlock];
  double wjx[kPairBlock], wjy[kPairBlock], wjz[kPairBlock];
  // Pair coefficients (contact/pair_table.hpp): E*, G* (Pa), mu, mu_r, eta, sqrt(S_t/S_n), k (J/m^3).
  double youngs_pa[kPairBlock], shear_pa[kPairBlock], friction[kPairBlock], rolling_friction[kPairBlock];
  double damping_factor[kPairBlock], tangential_damping_ratio[kPairBlock], cohesion_j_m3[kPairBlock];
  // History, read and updated: tangential spring (m), rolling spring torque (N m).
  double sx[kPairBlock], sy[kPairBlock], sz[kPairBlock];
  double mx[kPairBlock], my[kPairBlock], mz[kPairBlock];
  // Outputs: force on i (N, -force on j), torques on i and on j (N m).
  double fx[kPairBlock], fy[kPairBlock], fz[kPairBlock];
  double tix[kPairBlock], tiy[kPairBlock], tiz[kPairBlock];
  double tjx[kPairBlock], tjy[kPairBlock], tjz[kPairBlock];
  // Intermediates between the stages.
  double nx[kPairBlock], ny[kPairBlock], nz[kPairBlock], dist_m[kPairBlock];
  double arm_i_m[kPairBlock], arm_j_m[kPairBlock], r_eff_m[kPairBlock];
  double vtx[kPairBlock], vty[kPairBlock], vtz[kPairBlock];
  double normal_force_n[kPairBlock], normal_stiffness_n_m[kPairBlock], contact_radius_m[kPairBlock];
  double normal_damping_n_s_m[kPairBlock];
  double ftx[kPairBlock], fty[kPairBlock], ftz[kPairBlock];
  double rollx[kPairBlock], rolly[kPairBlock], rollz[kPairBlock];
};

struct PairKernelOptions {
  double history_dt_s = 0.0;  // 0: forces only, no history increment
  bool allow_pull = false;
  CoulombTest coulomb = CoulombTest::spring_and_dashpot;
  HistoryFrame frame = HistoryFrame::rotate;
  RollingModel rolling = RollingModel::none;
};

// Forces, torques and updated histories of the block's `count` contacts.
void pair_block_forces(PairBlock& block, const PairKernelOptions& options);

}  // namespace scree
