// scree-sim: runs one job spec locally (a flume, or an angle-of-repose test) and writes its result document.
//   scree-sim run JOB.json --out RESULT.json [--threads N] [--vtk DIR] [--progress]
//                 [--state-out STATE.json] [--state-in STATE.json] [--final-state-out FINAL.json]
//   scree-sim validate JOB.json
//   scree-sim schema
//   scree-sim calibrate --experiment EXP.json --base JOB.json --out REPORT.json [...] (cli/calibrate_command.hpp)
// Exit codes: 0 success, 2 invalid spec or usage (errors on stderr), 1 failed run.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli/progress_line.hpp"
#ifdef SCREE_WITH_CALIBRATE
#include "cli/calibrate_command.hpp"
#endif
#ifdef SCREE_WITH_REPOSE
#include "repose/run_repose_job.hpp"
#endif
#include "scenario/run_flume_job.hpp"
#include "scenario/vtk_writer.hpp"
#include "spec/job_spec_json.hpp"

namespace {

using namespace scree;

constexpr int kExitOk = 0, kExitFailed = 1, kExitInvalid = 2;

const char* kUsage =
    "usage:\n"
    "  scree-sim run JOB.json --out RESULT.json [--threads N] [--vtk DIR] [--progress] [--json-progress]\n"
    "                [--state-out STATE.json] [--state-in STATE.json] [--final-state-out FINAL.json]\n"
    "  scree-sim validate JOB.json\n"
    "  scree-sim schema\n"
    "\n"
    "  run       run the job and write its result document (JSON)\n"
    "  validate  check a job spec; prints every problem as 'pointer: message'\n"
    "  schema    print the job spec's JSON Schema (2020-12)\n"
    "\n"
    "  --threads N       OpenMP threads (default: all cores)\n"
    "  --vtk DIR         write ParaView files (grains.pvd, base.vtu, walls.vtu) at each output time\n"
    "  --progress        a progress line on stderr: simulated time, speed, ETA\n"
    "  --json-progress   progress as one JSON object per line on stdout (for programs)\n"
    "  --state-out FILE  write the settled tank at the gate opening (particles, walls) as JSON\n"
    "  --state-in FILE   skip the fill and settling: start the flow from a state written by --state-out\n"
    "  --final-state-out FILE  write the particles at the last output time (same format as --state-out)\n"
    "exit codes: 0 success, 2 invalid spec or usage, 1 the run failed\n"
#ifdef SCREE_WITH_CALIBRATE
    "\n"
    "calibrate (discrepancy workflow, docs/calibration.md):\n"
#endif
    ;

int usage_error(const std::string& message) {
  std::cerr << "scree-sim: " << message << "\n\n" << kUsage;
  return kExitInvalid;
}

// Reads and validates; prints errors. Returns the spec or nullopt.
std::optional<JobSpec> load_spec(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    std::cerr << "scree-sim: cannot read " << path << "\n";
    return std::nullopt;
  }
  std::stringstream text;
  text << in.rdbuf();
  ParseResult parsed = parse_job_spec_text(text.str());
  if (!parsed.spec) {
    std::cerr << path << ": invalid job spec (" << parsed.errors.size() << " problem"
              << (parsed.errors.size() == 1 ? "" : "s") << "):\n";
    for (const FieldError& e : parsed.errors)
      std::cerr << "  " << (e.pointer.empty() ? "(document)" : e.pointer) << ": " << e.message << "\n";
  }
  return parsed.spec;
}

int cmd_validate(const std::vector<std::string>& args) {
  if (args.size() != 1) return usage_error("validate takes one JOB.json");
  const auto spec = load_spec(args[0]);
  if (!spec) return kExitInvalid;
  if (spec->scenario == "flume")
    std::cout << args[0] << ": valid (" << spec->species.size() << " species, " << spec->flume.segments.size()
              << " segments)\n";
  else
    std::cout << args[0] << ": valid (scenario " << spec->scenario << ", " << spec->species.size() << " species)\n";
  return kExitOk;
}

// The angle-of-repose test (scenario "repose"): its own run and result document (docs/repose.md).
// `partial_path` exists (the caller probed it); the result is written there and renamed into place.
int run_repose(const JobSpec& spec, const std::string& job_path, const std::string& out_path,
               const std::string& partial_path, int threads, bool progress) {
#ifdef SCREE_WITH_REPOSE
  try {
    repose::ReposeRunOptions options;
    options.threads = threads;
    ProgressLine line(std::cerr);
    if (progress) {
      options.progress_interval_wall_s = 0.5;
      options.on_progress = [&](const RunProgress& p) {
        line.show(p);
        return true;
      };
    }
    const repose::ReposeResult result = repose::run_repose_job(spec, options);
    if (progress) line.finish();
    std::ofstream out(partial_path);
    out << repose::to_json(result).dump(1) << "\n";
    if (!out.flush() || std::rename(partial_path.c_str(), out_path.c_str()) != 0) {
      std::cerr << "scree-sim: writing " << out_path << " failed\n";
      return kExitFailed;
    }
    std::fprintf(stderr, "scree-sim: %s -> %s: %zu grains (%zu lost), angle of repose %s deg, %s after %.2f s, %.1f s wall\n",
                 job_path.c_str(), out_path.c_str(), result.stats.grains, result.stats.grains_lost,
                 result.angle.angle_deg ? std::to_string(*result.angle.angle_deg).c_str() : "n/a",
                 std::string(to_string(result.stats.ended_by)).c_str(), result.stats.simulated_time_s,
                 result.stats.wall_s);
    return kExitOk;
  } catch (const InvalidInput& e) {
    std::remove(partial_path.c_str());
    std::cerr << job_path << ": invalid job spec:\n";
    for (const FieldError& fe : e.errors()) std::cerr << "  " << fe.pointer << ": " << fe.message << "\n";
    return kExitInvalid;
  } catch (const std::exception& e) {
    std::remove(partial_path.c_str());
    std::cerr << "scree-sim: run failed: " << e.what() << "\n";
    return kExitFailed;
  }
#else
  (void)spec;
  (void)out_path;
  (void)threads;
  (void)progress;
  std::remove(partial_path.c_str());
  std::cerr << "scree-sim: " << job_path << " is a repose job, and this build has no repose module (SCREE_MODULES)\n";
  return kExitFailed;
#endif
}

int cmd_run(const std::vector<std::string>& args) {
  std::string job_path, out_path, vtk_dir, state_out_path, state_in_path, final_state_path;
  int threads = 0;
  bool progress = false, json_progress = false;
  for (std::size_t a = 0; a < args.size(); ++a) {
    const std::string& arg = args[a];
    auto value = [&](const char* flag) -> std::optional<std::string> {
      if (a + 1 >= args.size()) return std::nullopt;
      (void)flag;
      return args[++a];
    };
    if (arg == "--out") {
      auto v = value("--out");
      if (!v) return usage_error("--out needs a file");
      out_path = *v;
    } else if (arg == "--threads") {
      auto v = value("--threads");
      try {
        threads = v ? std::stoi(*v) : 0;
      } catch (...) {
        threads = 0;
      }
      if (threads <= 0) return usage_error("--threads needs a positive integer");
    } else if (arg == "--vtk") {
      auto v = value("--vtk");
      if (!v) return usage_error("--vtk needs a directory");
      vtk_dir = *v;
    } else if (arg == "--state-out" || arg == "--state-in" || arg == "--final-state-out") {
      auto v = value(arg.c_str());
      if (!v) return usage_error(arg + " needs a file");
      (arg == "--state-out" ? state_out_path : arg == "--state-in" ? state_in_path : final_state_path) = *v;
    } else if (arg == "--progress") {
      progress = true;
    } else if (arg == "--json-progress") {
      json_progress = true;
    } else if (!arg.empty() && arg[0] == '-') {
      return usage_error("unknown option " + arg);
    } else if (job_path.empty()) {
      job_path = arg;
    } else {
      return usage_error("unexpected argument " + arg);
    }
  }
  if (job_path.empty()) return usage_error("run needs a JOB.json");
  if (out_path.empty()) return usage_error("run needs --out RESULT.json");
  const auto spec = load_spec(job_path);
  if (!spec) return kExitInvalid;
  // The result is written to a side file and renamed into place at the end, so a reader never
  // sees a partial result; creating it now fails fast when the destination is not writable.
  const std::string partial_path = out_path + ".partial";
  {
    std::ofstream probe(partial_path);
    if (!probe) {
      std::cerr << "scree-sim: cannot write " << out_path << " (creating " << partial_path << " failed)\n";
      return kExitFailed;
    }
  }

  if (spec->scenario == "repose") {
    if (!vtk_dir.empty() || !state_out_path.empty() || !state_in_path.empty() || !final_state_path.empty() ||
        json_progress) {
      std::remove(partial_path.c_str());
      return usage_error("--vtk, --state-out, --state-in, --final-state-out and --json-progress are for flume jobs");
    }
    return run_repose(*spec, job_path, out_path, partial_path, threads, progress);
  }

  RunHooks hooks;
  hooks.threads = threads;
  if (!state_in_path.empty()) {
    try {
      hooks.initial_state = std::make_shared<const SettledState>(read_settled_state_file(state_in_path));
    } catch (const InvalidInput& e) {
      std::remove(partial_path.c_str());
      std::cerr << state_in_path << ": invalid settled state:\n";
      for (const FieldError& fe : e.errors()) std::cerr << "  " << fe.pointer << ": " << fe.message << "\n";
      return kExitInvalid;
    } catch (const std::exception& e) {
      std::remove(partial_path.c_str());
      std::cerr << "scree-sim: " << e.what() << "\n";
      return kExitInvalid;
    }
  }
  if (!state_out_path.empty())
    hooks.on_settled = [&](const FlumeScenario& sc) { write_settled_state_file(state_out_path, capture_settled_state(sc)); };
  ProgressLine line(std::cerr);
  if (progress || json_progress) {
    hooks.progress_interval_wall_s = json_progress ? 1.0 : 0.5;
    hooks.on_progress = [&](const RunProgress& p) {
      if (progress) line.show(p);
      if (json_progress) std::cout << progress_json(p) << std::endl;
      return true;
    };
  }
  std::unique_ptr<VtkSeriesWriter> vtk;
  if (!vtk_dir.empty()) {
    try {
      vtk = std::make_unique<VtkSeriesWriter>(vtk_dir);
    } catch (const std::exception& e) {
      std::cerr << "scree-sim: " << e.what() << "\n";
      return kExitFailed;
    }
  }
  std::optional<SettledState> final_state;
  std::vector<std::string> species_names;
  for (const SpeciesSpec& s : spec->species) species_names.push_back(s.name);
  if (vtk || !final_state_path.empty()) {
    hooks.on_output = [&](const Simulation& sim, double t, std::size_t frame) {
      if (vtk) {
        if (frame == 0) vtk->write_static(sim);
        vtk->write_frame(sim, t, frame);
      }
      if (!final_state_path.empty()) final_state = capture_state(sim, species_names);
    };
  }
  try {
    const ResultDocument result = run_flume_job(*spec, hooks);
    if (progress) line.finish();
    if (final_state) write_settled_state_file(final_state_path, *final_state);
    {
      std::ofstream out(partial_path);
      out << to_json(result).dump(1) << "\n";
      if (!out.flush()) {
        std::cerr << "scree-sim: writing " << partial_path << " failed\n";
        return kExitFailed;
      }
    }
    if (std::rename(partial_path.c_str(), out_path.c_str()) != 0) {
      std::cerr << "scree-sim: cannot move " << partial_path << " to " << out_path << "\n";
      return kExitFailed;
    }
    std::fprintf(stderr, "scree-sim: %s -> %s: %zu grains, runout x95 %s m, %s after %.2f s simulated, %.1f s wall\n",
                 job_path.c_str(), out_path.c_str(), result.stats.particles_moving,
                 result.runout ? std::to_string(result.runout->x95_m).c_str() : "n/a",
                 std::string(to_string(result.stats.ended_by)).c_str(), result.stats.simulated_time_s,
                 result.stats.wall_s);
    return kExitOk;
  } catch (const InvalidInput& e) {
    std::remove(partial_path.c_str());
    if (progress) line.finish();
    if (state_in_path.empty())
      std::cerr << job_path << ": invalid job spec:\n";
    else  // pointers may also be into the state (a state written for another job spec)
      std::cerr << job_path << " with " << state_in_path << ": invalid job spec or settled state:\n";
    for (const FieldError& fe : e.errors()) std::cerr << "  " << fe.pointer << ": " << fe.message << "\n";
    return kExitInvalid;
  } catch (const std::exception& e) {
    std::remove(partial_path.c_str());
    if (progress) line.finish();
    std::cerr << "scree-sim: run failed: " << e.what() << "\n";
    return kExitFailed;
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::cout << kUsage;
#ifdef SCREE_WITH_CALIBRATE
    std::cout << cli::kCalibrateUsage;
#endif
    return args.empty() ? kExitInvalid : kExitOk;
  }
  const std::string command = args[0];
  args.erase(args.begin());
  if (command == "run") return cmd_run(args);
  if (command == "validate") return cmd_validate(args);
#ifdef SCREE_WITH_CALIBRATE
  if (command == "calibrate") return cli::calibrate_command(args);
#endif
  if (command == "schema") {
    std::cout << job_schema_text() << "\n";
    return kExitOk;
  }
  return usage_error("unknown command '" + command + "'");
}
