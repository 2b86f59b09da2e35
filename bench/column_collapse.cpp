// Benchmark: a dense column of ~10 000 spheres (10-20 mm, 2650 kg/m3, E = 1e9 Pa) collapsing onto
// a bed of fixed 10 mm spheres. Reports moving-particle-steps per second for each thread count and
// the memory per particle and per contact. Usage:
//   scree-bench-column [--steps N] [--threads 1,2] [--out report.json]
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "bench_common.hpp"
#include "core/rng.hpp"
#include "simulation/simulation.hpp"

namespace {

using namespace scree;

Simulation make_column() {
  Rng rng(2024);
  ParticleStore store;
  const double spacing = 0.0205;  // > largest diameter: no initial overlap
  const int nx = 20, ny = 20, nz = 25;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        ParticleInit p;
        p.position_m = Vec3((i - nx / 2 + 0.5) * spacing, (j - ny / 2 + 0.5) * spacing, 0.02 + k * spacing);
        p.radius_m = 0.5 * rng.uniform(0.010, 0.020);
        p.density_kg_m3 = 2650;
        p.material = 0;
        store.add(p);
      }
  const double bed_d = 0.010, half = 0.6;
  for (double y = -half; y <= half; y += bed_d * std::sqrt(3.0) / 2) {
    const int row = static_cast<int>(std::lround((y + half) / (bed_d * std::sqrt(3.0) / 2)));
    for (double x = -half + (row % 2) * 0.5 * bed_d; x <= half; x += bed_d) {
      ParticleInit p;
      p.position_m = Vec3(x, y, 0.5 * bed_d);
      p.radius_m = 0.5 * bed_d;
      p.density_kg_m3 = 2650;
      p.material = 1;
      p.fixed = true;
      store.add(p);
    }
  }
  SimulationSettings s;
  s.rolling_model = RollingModel::epsd2;
  const std::vector<Material> materials{{"grain", 1e9, 0.25}, {"base", 1e9, 0.25}};
  std::vector<std::vector<InteractionParameters>> ip(2, std::vector<InteractionParameters>(2));
  ip[0][0] = {0.5, 0.2, 0.2};
  ip[0][1] = ip[1][0] = {0.18, 0.2, 0.2};
  ip[1][1] = {0.5, 0.2, 0.2};
  std::vector<Wall> walls{Wall::rectangle(Vec3(-1, -1, 0), Vec3(2, 0, 0), Vec3(0, 2, 0), 1)};
  return Simulation(s, materials, ip, std::move(store), walls);
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t steps = 2000;
  std::vector<int> threads{1, 2};
  std::string out_path;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--steps" && a + 1 < argc)
      steps = std::stoul(argv[++a]);
    else if (arg == "--threads" && a + 1 < argc)
      threads = bench::parse_thread_counts(argv[++a]);
    else if (arg == "--out" && a + 1 < argc)
      out_path = argv[++a];
    else {
      std::cerr << "usage: scree-bench-column [--steps N] [--threads 1,2] [--out report.json]\n";
      return 2;
    }
  }
  nlohmann::json report;
  report["benchmark"] = "column_collapse";
  report["steps"] = steps;
  // Warm up until the column has dropped onto the bed and collapses (dense contacts), then time
  // every thread count from copies of that same state.
  omp_set_num_threads(threads.back());
  Simulation warm = make_column();
  const auto warm_start = bench::Clock::now();
  warm.run_until(0.25);
  std::printf("warm-up to t = %.3f s: %.1f s wall\n", warm.time_s(), bench::seconds_since(warm_start));
  for (int t : threads) {
    omp_set_num_threads(t);
    Simulation sim = warm;
    const std::uint64_t rebuilds0 = sim.neighbor_rebuilds();
    const auto start = bench::Clock::now();
    sim.run_steps(steps);
    const double wall_s = bench::seconds_since(start);
    const auto d = sim.diagnostics();
    const auto mem = sim.memory_usage();
    const double rate = static_cast<double>(sim.particles().moving_count()) * static_cast<double>(steps) / wall_s;
    const std::size_t contacts = d.contacts_moving_moving + d.contacts_moving_fixed + d.contacts_moving_wall;
    nlohmann::json run{{"threads", t},
                       {"moving_particles", sim.particles().moving_count()},
                       {"fixed_particles", sim.particles().fixed_count()},
                       {"time_step_s", sim.time_step_s()},
                       {"wall_s", wall_s},
                       {"moving_particle_steps_per_s", rate},
                       {"neighbor_rebuilds", sim.neighbor_rebuilds() - rebuilds0},
                       {"pairs_listed", mem.pairs},
                       {"contacts", contacts},
                       {"coordination_moving", d.coordination_moving()},
                       {"bytes_per_particle", static_cast<double>(mem.particle_bytes) / sim.particles().size()},
                       {"bytes_per_listed_pair", mem.pairs ? static_cast<double>(mem.contact_bytes) / mem.pairs : 0.0}};
    std::printf(
        "threads %d: %zu moving + %zu fixed, %zu steps in %.2f s -> %.3g moving-particle-steps/s "
        "(%zu contacts, Z %.2f, %.0f B/particle, %.0f B/listed pair)\n",
        t, sim.particles().moving_count(), sim.particles().fixed_count(), steps, wall_s, rate, contacts,
        d.coordination_moving(), run["bytes_per_particle"].get<double>(), run["bytes_per_listed_pair"].get<double>());
    report["runs"].push_back(run);
  }
  if (report["runs"].size() >= 2) {
    const double r1 = report["runs"][0]["moving_particle_steps_per_s"],
                 r2 = report["runs"][1]["moving_particle_steps_per_s"];
    report["speedup"] = r2 / r1;
    std::printf("speedup %d -> %d threads: %.2fx\n", threads[0], threads[1], r2 / r1);
  }
  if (!out_path.empty()) std::ofstream(out_path) << report.dump(2) << "\n";
  return 0;
}
