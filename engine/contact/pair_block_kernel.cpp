// The vectorised pair contact law (see pair_block_kernel.hpp). Each loop below is one sub-model
// over the whole block, written branch-free (both sides computed, the result selected) so that
// the compiler vectorises it; every expression keeps the operation order of the reference
// functions (and of Eigen's 3-vector dot product, (x x' + y y') + z z'), so the results are
// the same bits. This file is compiled with -fno-math-errno and -fno-trapping-math, so that sqrt
// and the selects vectorise; neither changes a computed value (errno and FP traps are never used).
#include "contact/pair_block_kernel.hpp"

#include <cmath>
#include <numbers>

namespace scree {
namespace {

#define SCREE_SIMD _Pragma("omp simd")

inline double dot3(double ax, double ay, double az, double bx, double by, double bz) {
  return (ax * bx + ay * by) + az * bz;
}

// Geometry, relative velocity and the Hertz normal force (normal_hertz.hpp).
[[gnu::always_inline]] inline void normal_stage(PairBlock& b, std::size_t count, bool allow_pull) {
  SCREE_SIMD
  for (std::size_t s = 0; s < count; ++s) {
    const double dist = std::sqrt(b.dist2[s]);
    const double nx = b.dx[s] / dist, ny = b.dy[s] / dist, nz = b.dz[s] / dist;
    const double ri = b.radius_i_m[s], rj = b.radius_j_m[s];
    const double r_sum = ri + rj;
    const double overlap = r_sum - dist;
    const double arm_i = ri - 0.5 * overlap;  // centre to contact point
    const double arm_j = rj - 0.5 * overlap;
    const double r_eff = ri * rj / r_sum;
    // A fixed partner (mass 0 here) has infinite mass: the effective mass is the moving one's.
    const double mi = b.mass_i_kg[s], mj = b.mass_j_kg[s];
    const double m_eff = mj == 0.0 ? mi : mi * mj / (mi + mj);
    // v_rel = (v_i - v_j) - (arm_i w_i + arm_j w_j) x n
    const double ax = arm_i * b.wix[s] + arm_j * b.wjx[s];
    const double ay = arm_i * b.wiy[s] + arm_j * b.wjy[s];
    const double az = arm_i * b.wiz[s] + arm_j * b.wjz[s];
    const double vx = b.dvx[s] - (ay * nz - az * ny);
    const double vy = b.dvy[s] - (az * nx - ax * nz);
    const double vz = b.dvz[s] - (ax * ny - ay * nx);
    const double vn = dot3(vx, vy, vz, nx, ny, nz);
    // Hertz: a = sqrt(R* d), S_n = 2 E* a, k_n = 2/3 S_n, gamma_n = eta sqrt(m* S_n).
    const double a = std::sqrt(r_eff * overlap);
    const double sn = 2.0 * b.youngs_pa[s] * a;
    const double kn = (2.0 / 3.0) * sn;
    const double elastic = kn * overlap;
    const double gamma = b.damping_factor[s] * std::sqrt(m_eff * sn);
    const double f = elastic - gamma * vn;
    b.normal_force_n[s] = (f < 0.0) & !allow_pull ? 0.0 : f;
    b.normal_stiffness_n_m[s] = kn;
    b.contact_radius_m[s] = a;
    b.normal_damping_n_s_m[s] = gamma;
    b.dist_m[s] = dist;
    b.nx[s] = nx;
    b.ny[s] = ny;
    b.nz[s] = nz;
    b.arm_i_m[s] = arm_i;
    b.arm_j_m[s] = arm_j;
    b.r_eff_m[s] = r_eff;
    b.vtx[s] = vx - vn * nx;
    b.vty[s] = vy - vn * ny;
    b.vtz[s] = vz - vn * nz;
  }
}

// rotate_into_plane (tangential_history.hpp) on lane s of a stored vector: project onto the plane
// normal to n and restore the length; a zero vector, or one that projects to zero, is left alone.
[[gnu::always_inline]] inline void rotate_lane(double& x, double& y, double& z, double nx, double ny, double nz) {
  const double len2 = dot3(x, y, z, x, y, z);
  const double t = dot3(x, y, z, nx, ny, nz);
  const double px = x - t * nx, py = y - t * ny, pz = z - t * nz;
  const double new_len2 = dot3(px, py, pz, px, py, pz);
  const double k = std::sqrt(len2 / new_len2);
  const bool project = len2 != 0.0;
  const bool rescale = project & (new_len2 > 0.0);
  x = rescale ? px * k : (project ? px : x);
  y = rescale ? py * k : (project ? py : y);
  z = rescale ? pz * k : (project ? pz : z);
}

// Tangential spring with history and its Coulomb test (tangential_history_force).
[[gnu::always_inline]] inline void tangential_stage(PairBlock& b, std::size_t count, double dt, CoulombTest coulomb,
                                                    HistoryFrame frame) {
  if (frame == HistoryFrame::rotate) {
    SCREE_SIMD
    for (std::size_t s = 0; s < count; ++s) {
      double x = b.sx[s], y = b.sy[s], z = b.sz[s];
      rotate_lane(x, y, z, b.nx[s], b.ny[s], b.nz[s]);
      b.sx[s] = x + b.vtx[s] * dt;
      b.sy[s] = y + b.vty[s] * dt;
      b.sz[s] = z + b.vtz[s] * dt;
    }
  } else {
    SCREE_SIMD
    for (std::size_t s = 0; s < count; ++s) {
      const double x = b.sx[s] + b.vtx[s] * dt, y = b.sy[s] + b.vty[s] * dt, z = b.sz[s] + b.vtz[s] * dt;
      const double t = dot3(x, y, z, b.nx[s], b.ny[s], b.nz[s]);
      b.sx[s] = x - t * b.nx[s];
      b.sy[s] = y - t * b.ny[s];
      b.sz[s] = z - t * b.nz[s];
    }
  }
  if (coulomb == CoulombTest::spring_and_dashpot) {
    SCREE_SIMD
    for (std::size_t s = 0; s < count; ++s) {
      const double st = 8.0 * b.shear_pa[s] * b.contact_radius_m[s];
      const double gamma = b.normal_damping_n_s_m[s] * b.tangential_damping_ratio[s];
      const double cap = b.friction[s] * std::abs(b.normal_force_n[s]);
      const double fx = -st * b.sx[s] - gamma * b.vtx[s];
      const double fy = -st * b.sy[s] - gamma * b.vty[s];
      const double fz = -st * b.sz[s] - gamma * b.vtz[s];
      const double ft2 = dot3(fx, fy, fz, fx, fy, fz);
      const bool slide = ft2 > cap * cap;
      const double scale = cap / std::sqrt(ft2);
      const double gx = slide ? fx * scale : fx, gy = slide ? fy * scale : fy, gz = slide ? fz * scale : fz;
      // On sliding the spring alone carries the Coulomb force: xi = -F_t / S_t.
      const bool reset = slide & (st > 0.0);
      b.sx[s] = reset ? -gx / st : (slide ? 0.0 : b.sx[s]);
      b.sy[s] = reset ? -gy / st : (slide ? 0.0 : b.sy[s]);
      b.sz[s] = reset ? -gz / st : (slide ? 0.0 : b.sz[s]);
      b.ftx[s] = gx;
      b.fty[s] = gy;
      b.ftz[s] = gz;
    }
  } else {
    SCREE_SIMD
    for (std::size_t s = 0; s < count; ++s) {
      const double st = 8.0 * b.shear_pa[s] * b.contact_radius_m[s];
      const double gamma = b.normal_damping_n_s_m[s] * b.tangential_damping_ratio[s];
      const double cap = b.friction[s] * std::abs(b.normal_force_n[s]);
      const double px = -st * b.sx[s], py = -st * b.sy[s], pz = -st * b.sz[s];
      const double spring2 = dot3(px, py, pz, px, py, pz);
      const bool slide = spring2 > cap * cap;
      const double scale = cap / std::sqrt(spring2);
      const double cx = scale * px, cy = scale * py, cz = scale * pz;
      b.sx[s] = slide ? -cx / st : b.sx[s];
      b.sy[s] = slide ? -cy / st : b.sy[s];
      b.sz[s] = slide ? -cz / st : b.sz[s];
      b.ftx[s] = slide ? cx : px - gamma * b.vtx[s];
      b.fty[s] = slide ? cy : py - gamma * b.vty[s];
      b.ftz[s] = slide ? cz : pz - gamma * b.vtz[s];
    }
  }
}

// Rolling resistance (rolling_resistance.hpp). w = omega_rel - (omega_rel . n) n.
[[gnu::always_inline]] inline void rolling_stage(PairBlock& b, std::size_t count, double dt, RollingModel model,
                                                 HistoryFrame frame) {
  if (model == RollingModel::none) {
    SCREE_SIMD
    for (std::size_t s = 0; s < count; ++s) b.rollx[s] = b.rolly[s] = b.rollz[s] = 0.0;
    return;
  }
  if (model == RollingModel::cdt) {
    SCREE_SIMD
    for (std::size_t s = 0; s < count; ++s) {
      const double ox = b.wix[s] - b.wjx[s], oy = b.wiy[s] - b.wjy[s], oz = b.wiz[s] - b.wjz[s];
      const double t = dot3(ox, oy, oz, b.nx[s], b.ny[s], b.nz[s]);
      const double wx = ox - t * b.nx[s], wy = oy - t * b.ny[s], wz = oz - t * b.nz[s];
      const double wlen = std::sqrt(dot3(wx, wy, wz, wx, wy, wz));
      const bool off = (wlen == 0.0) | (b.rolling_friction[s] == 0.0);
      const double k = -b.rolling_friction[s] * b.r_eff_m[s] * std::abs(b.normal_force_n[s]) / wlen;
      b.rollx[s] = off ? 0.0 : k * wx;
      b.rolly[s] = off ? 0.0 : k * wy;
      b.rollz[s] = off ? 0.0 : k * wz;
    }
    return;
  }
  const bool epsd2 = model == RollingModel::epsd2;
  const bool rotate = frame == HistoryFrame::rotate;
  SCREE_SIMD
  for (std::size_t s = 0; s < count; ++s) {
    const double nx = b.nx[s], ny = b.ny[s], nz = b.nz[s];
    const double ox = b.wix[s] - b.wjx[s], oy = b.wiy[s] - b.wjy[s], oz = b.wiz[s] - b.wjz[s];
    const double t = dot3(ox, oy, oz, nx, ny, nz);
    const double wx = ox - t * nx, wy = oy - t * ny, wz = oz - t * nz;
    const double r_eff = b.r_eff_m[s];
    // epsd: k_r = 2.25 k_n (mu_r R*)^2; epsd2: k_r = k_t R*^2 with k_t = 8 G* a.
    const double mu_r_r = b.rolling_friction[s] * r_eff;
    const double kr_epsd = 2.25 * b.normal_stiffness_n_m[s] * mu_r_r * mu_r_r;
    const double kt = 8.0 * b.shear_pa[s] * b.contact_radius_m[s];
    const double kr_epsd2 = kt * r_eff * r_eff;
    const double kr = epsd2 ? kr_epsd2 : kr_epsd;
    double x = b.mx[s], y = b.my[s], z = b.mz[s];
    if (rotate) rotate_lane(x, y, z, nx, ny, nz);
    const double step = kr * dt;
    x = x - step * wx;
    y = y - step * wy;
    z = z - step * wz;
    const double cap = b.rolling_friction[s] * r_eff * std::abs(b.normal_force_n[s]);
    const double m2 = dot3(x, y, z, x, y, z);
    const double scale = cap / std::sqrt(m2);
    const bool plastic = m2 > cap * cap;
    x = plastic ? x * scale : x;
    y = plastic ? y * scale : y;
    z = plastic ? z * scale : z;
    // mu_r = 0: the spring holds no torque.
    const bool off = b.rolling_friction[s] == 0.0;
    b.mx[s] = b.rollx[s] = off ? 0.0 : x;
    b.my[s] = b.rolly[s] = off ? 0.0 : y;
    b.mz[s] = b.rollz[s] = off ? 0.0 : z;
  }
}

// Cohesion (cohesion_sjkr.hpp), the total force and the two torques.
[[gnu::always_inline]] inline void assemble_stage(PairBlock& b, std::size_t count) {
  SCREE_SIMD
  for (std::size_t s = 0; s < count; ++s) {
    const double nx = b.nx[s], ny = b.ny[s], nz = b.nz[s];
    const double ftx = b.ftx[s], fty = b.fty[s], ftz = b.ftz[s];
    const double cx = ny * ftz - nz * fty, cy = nz * ftx - nx * ftz, cz = nx * fty - ny * ftx;  // n x F_t
    const double dist = b.dist_m[s], ri = b.radius_i_m[s], rj = b.radius_j_m[s];
    const double p = (dist - ri - rj) * (dist + ri - rj) * (dist - ri + rj) * (dist + ri + rj);
    const double area = -std::numbers::pi / 4.0 * p / (dist * dist);
    const double k = b.cohesion_j_m3[s];
    const double fn = k > 0.0 ? b.normal_force_n[s] - k * area : b.normal_force_n[s];
    b.fx[s] = fn * nx + ftx;
    b.fy[s] = fn * ny + fty;
    b.fz[s] = fn * nz + ftz;
    const double ai = -b.arm_i_m[s], aj = -b.arm_j_m[s];
    b.tix[s] = ai * cx + b.rollx[s];
    b.tiy[s] = ai * cy + b.rolly[s];
    b.tiz[s] = ai * cz + b.rollz[s];
    b.tjx[s] = aj * cx - b.rollx[s];
    b.tjy[s] = aj * cy - b.rolly[s];
    b.tjz[s] = aj * cz - b.rollz[s];
  }
}

}  // namespace

// On x86-64 an AVX2 clone (4 lanes) is chosen at load time where the CPU has it; elsewhere the
// portable build's own vectors are used. Not in a ThreadSanitizer or AddressSanitizer build: the
// clone's resolver runs while the dynamic loader relocates the program, before the sanitizer's
// runtime is up, and its instrumented code crashed every run of such a scree-sim (SIGSEGV in
// pair_block_forces [clone .resolver]).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_THREAD__) && \
    !defined(__SANITIZE_ADDRESS__)
__attribute__((target_clones("avx2", "default")))
#endif
void pair_block_forces(PairBlock& block, const PairKernelOptions& options) {
  const std::size_t count = block.count;
  normal_stage(block, count, options.allow_pull);
  tangential_stage(block, count, options.history_dt_s, options.coulomb, options.frame);
  rolling_stage(block, count, options.history_dt_s, options.rolling, options.frame);
  assemble_stage(block, count);
}

}  // namespace scree
