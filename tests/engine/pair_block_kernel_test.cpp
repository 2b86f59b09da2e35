// The vectorised pair kernel (contact/pair_block_kernel.hpp) against the per-contact reference
// functions it must equal bit for bit: hertz_normal, tangential_history_force, the Rolling
// models and sjkr cohesion, for every model combination, on random contacts that stick, slide,
// roll elastically and plastically, with and without stored history, fixed partners, zero
// friction and zero rolling friction.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "contact/cohesion_sjkr.hpp"
#include "contact/normal_hertz.hpp"
#include "contact/pair_block_kernel.hpp"
#include "contact/rolling_resistance.hpp"
#include "contact/tangential_history.hpp"

namespace scree {
namespace {

struct Contact {
  Vec3 offset_m, dv_m_s, wi, wj, shear_m, rolling_n_m;
  double ri_m = 0, rj_m = 0, mi_kg = 0, mj_kg = 0;  // mj = 0: fixed partner
  PairCoefficients c;
};

struct Expected {
  Vec3 force_n, torque_i_n_m, torque_j_n_m, shear_m, rolling_n_m;
};

Vec3 random_unit(std::mt19937_64& g) {
  std::normal_distribution<double> n(0.0, 1.0);
  Vec3 v(n(g), n(g), n(g));
  return v / v.norm();
}

Contact random_contact(std::mt19937_64& g) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Contact k;
  k.ri_m = 0.002 + 0.02 * u(g);
  k.rj_m = 0.002 + 0.02 * u(g);
  const double overlap = (u(g) < 0.1 ? 1e-9 : 1e-5 + 0.01 * u(g)) * std::min(k.ri_m, k.rj_m);
  k.offset_m = (k.ri_m + k.rj_m - overlap) * random_unit(g);
  k.mi_kg = 2650.0 * 4.18879 * std::pow(k.ri_m, 3);
  k.mj_kg = u(g) < 0.2 ? 0.0 : 2650.0 * 4.18879 * std::pow(k.rj_m, 3);
  k.dv_m_s = (u(g) < 0.1 ? 0.0 : 2.0 * u(g)) * random_unit(g);
  k.wi = (u(g) < 0.1 ? 0.0 : 50.0 * u(g)) * random_unit(g);
  k.wj = k.mj_kg == 0.0 ? Vec3::Zero() : Vec3((50.0 * u(g)) * random_unit(g));
  // Stored springs: none, small (sticking) or large (sliding / plastic rolling at once).
  const double which = u(g);
  k.shear_m = which < 0.3 ? Vec3::Zero() : Vec3((which < 0.7 ? 1e-7 : 1e-3) * random_unit(g));
  k.rolling_n_m = u(g) < 0.3 ? Vec3::Zero() : Vec3((u(g) < 0.5 ? 1e-6 : 1.0) * random_unit(g));
  k.c.effective_youngs_pa = std::pow(10.0, 6.0 + 3.0 * u(g));
  k.c.effective_shear_pa = k.c.effective_youngs_pa * (0.3 + 0.2 * u(g));
  k.c.friction = u(g) < 0.1 ? 0.0 : 0.8 * u(g);
  k.c.rolling_friction = u(g) < 0.2 ? 0.0 : 0.3 * u(g);
  k.c.damping_factor = 2.0 * u(g);
  k.c.tangential_damping_ratio = std::sqrt(4.0 * k.c.effective_shear_pa / k.c.effective_youngs_pa);
  k.c.cohesion_energy_density_j_m3 = u(g) < 0.3 ? 2e4 * u(g) : 0.0;
  return k;
}

// The reference: one contact through the per-contact functions, as the wall loop does.
template <class Rolling>
Expected reference(const Contact& k, const PairKernelOptions& o) {
  Expected e{};
  const double dist = std::sqrt(k.offset_m.squaredNorm());
  const Vec3 n = k.offset_m / dist;
  const double r_sum = k.ri_m + k.rj_m;
  const double overlap = r_sum - dist;
  const double arm_i = k.ri_m - 0.5 * overlap, arm_j = k.rj_m - 0.5 * overlap;
  const double r_eff = k.ri_m * k.rj_m / r_sum;
  const double m_eff = k.mj_kg == 0.0 ? k.mi_kg : k.mi_kg * k.mj_kg / (k.mi_kg + k.mj_kg);
  const Vec3 v_rel = k.dv_m_s - (arm_i * k.wi + arm_j * k.wj).cross(n);
  const double vn = v_rel.dot(n);
  const Vec3 vt = v_rel - vn * n;
  const NormalContact normal = hertz_normal(overlap, vn, r_eff, m_eff, k.c, o.allow_pull);
  e.shear_m = k.shear_m;
  e.rolling_n_m = k.rolling_n_m;
  const Vec3 ft = tangential_history_force(e.shear_m, n, vt, o.history_dt_s, normal.force_n, normal.contact_radius_m,
                                           normal.damping_n_s_m, k.c, o.coulomb, o.frame);
  const Vec3 roll = Rolling::compute(e.rolling_n_m, n, k.wi - k.wj, o.history_dt_s, normal, r_eff, k.c, o.frame);
  const Vec3 n_cross_ft = n.cross(ft);
  double fn = normal.force_n;
  if (k.c.cohesion_energy_density_j_m3 > 0.0)
    fn -= sjkr_cohesion_force_n(k.c.cohesion_energy_density_j_m3, sphere_intersection_area_m2(dist, k.ri_m, k.rj_m));
  e.force_n = fn * n + ft;
  e.torque_i_n_m = -arm_i * n_cross_ft + roll;
  e.torque_j_n_m = -arm_j * n_cross_ft - roll;
  return e;
}

Expected reference_for(const Contact& k, const PairKernelOptions& o) {
  switch (o.rolling) {
    case RollingModel::none:
      return reference<RollingNone>(k, o);
    case RollingModel::cdt:
      return reference<RollingCdt>(k, o);
    case RollingModel::epsd:
      return reference<RollingEpsd>(k, o);
    case RollingModel::epsd2:
      return reference<RollingEpsd2>(k, o);
  }
  return {};
}

void fill(PairBlock& b, std::size_t s, const Contact& k) {
  b.dx[s] = k.offset_m.x(), b.dy[s] = k.offset_m.y(), b.dz[s] = k.offset_m.z();
  b.dist2[s] = k.offset_m.squaredNorm();
  b.radius_i_m[s] = k.ri_m, b.radius_j_m[s] = k.rj_m, b.mass_i_kg[s] = k.mi_kg, b.mass_j_kg[s] = k.mj_kg;
  b.dvx[s] = k.dv_m_s.x(), b.dvy[s] = k.dv_m_s.y(), b.dvz[s] = k.dv_m_s.z();
  b.wix[s] = k.wi.x(), b.wiy[s] = k.wi.y(), b.wiz[s] = k.wi.z();
  b.wjx[s] = k.wj.x(), b.wjy[s] = k.wj.y(), b.wjz[s] = k.wj.z();
  b.youngs_pa[s] = k.c.effective_youngs_pa, b.shear_pa[s] = k.c.effective_shear_pa;
  b.friction[s] = k.c.friction, b.rolling_friction[s] = k.c.rolling_friction;
  b.damping_factor[s] = k.c.damping_factor, b.tangential_damping_ratio[s] = k.c.tangential_damping_ratio;
  b.cohesion_j_m3[s] = k.c.cohesion_energy_density_j_m3;
  b.sx[s] = k.shear_m.x(), b.sy[s] = k.shear_m.y(), b.sz[s] = k.shear_m.z();
  b.mx[s] = k.rolling_n_m.x(), b.my[s] = k.rolling_n_m.y(), b.mz[s] = k.rolling_n_m.z();
}

// Bit-level equality, NaN never accepted.
void expect_same(const Vec3& want, double x, double y, double z, const std::string& what) {
  const double got[3] = {x, y, z};
  for (int c = 0; c < 3; ++c) {
    ASSERT_FALSE(std::isnan(got[c])) << what << "[" << c << "]";
    EXPECT_EQ(want[c], got[c]) << what << "[" << c << "]";
  }
}

TEST(PairBlockKernel, EqualsTheReferenceFunctionsBitForBitForEveryModel) {
  std::mt19937_64 g(20261215);
  const RollingModel rolling_models[] = {RollingModel::none, RollingModel::cdt, RollingModel::epsd,
                                         RollingModel::epsd2};
  const CoulombTest coulomb_tests[] = {CoulombTest::spring_and_dashpot, CoulombTest::spring_only};
  const HistoryFrame frames[] = {HistoryFrame::rotate, HistoryFrame::liggghts};
  std::size_t sliding = 0, plastic = 0, checked = 0;
  for (RollingModel rolling : rolling_models)
    for (CoulombTest coulomb : coulomb_tests)
      for (HistoryFrame frame : frames)
        for (bool pull : {false, true})
          for (double dt : {0.0, 1e-5}) {
            PairKernelOptions o;
            o.history_dt_s = dt, o.allow_pull = pull, o.coulomb = coulomb, o.frame = frame, o.rolling = rolling;
            // 61 contacts: a partial block, so both the vector lanes and the scalar tail run.
            PairBlock block;
            Contact contacts[61];
            for (std::size_t s = 0; s < 61; ++s) {
              contacts[s] = random_contact(g);
              fill(block, s, contacts[s]);
            }
            block.count = 61;
            pair_block_forces(block, o);
            for (std::size_t s = 0; s < 61; ++s) {
              const Expected e = reference_for(contacts[s], o);
              const std::string what = "contact " + std::to_string(s) + " rolling " + std::to_string(int(rolling)) +
                                       " coulomb " + std::to_string(int(coulomb)) + " frame " +
                                       std::to_string(int(frame)) + " pull " + std::to_string(pull) + " dt " +
                                       std::to_string(dt);
              expect_same(e.force_n, block.fx[s], block.fy[s], block.fz[s], what + " force");
              expect_same(e.torque_i_n_m, block.tix[s], block.tiy[s], block.tiz[s], what + " torque i");
              expect_same(e.torque_j_n_m, block.tjx[s], block.tjy[s], block.tjz[s], what + " torque j");
              expect_same(e.shear_m, block.sx[s], block.sy[s], block.sz[s], what + " shear");
              expect_same(e.rolling_n_m, block.mx[s], block.my[s], block.mz[s], what + " rolling spring");
              sliding += (contacts[s].shear_m - e.shear_m).norm() > 1e-6;
              plastic += e.rolling_n_m.norm() < 0.5 * contacts[s].rolling_n_m.norm();
              ++checked;
            }
          }
  // The random contacts really exercise the Coulomb and the rolling caps.
  EXPECT_GT(sliding, checked / 10);
  EXPECT_GT(plastic, checked / 20);
}

}  // namespace
}  // namespace scree
