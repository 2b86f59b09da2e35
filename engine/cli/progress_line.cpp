#include "cli/progress_line.hpp"

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

namespace scree {

ProgressLine::ProgressLine(std::ostream& out) : out_(out), terminal_(isatty(STDERR_FILENO) != 0) {}

void ProgressLine::show(const RunProgress& p) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-8s t = %6.3f / %.2f s  %5.1f%%  %.3g particle-steps/s  ETA %s", p.phase.c_str(),
                p.time_s, p.end_time_s, 100.0 * p.fraction, p.particle_steps_per_s,
                p.eta_s > 0 ? (std::to_string(static_cast<long>(p.eta_s + 0.5)) + " s").c_str() : "--");
  if (terminal_) {
    out_ << "\r" << buf << "\033[K" << std::flush;
  } else {
    out_ << buf << "\n" << std::flush;
  }
  shown_ = true;
}

void ProgressLine::finish() {
  if (terminal_ && shown_) out_ << "\n" << std::flush;
  shown_ = false;
}

std::string progress_json(const RunProgress& p) {
  return nlohmann::json{{"phase", p.phase},
                        {"time_s", p.time_s},
                        {"end_time_s", p.end_time_s},
                        {"fraction", p.fraction},
                        {"particle_steps_per_s", p.particle_steps_per_s},
                        {"eta_s", p.eta_s},
                        {"moving_particles", p.moving_particles},
                        {"kinetic_energy_mean_j", p.kinetic_energy_mean_j}}
      .dump();
}

std::function<bool(const RunProgress&)> progress_printer(ProgressLine& line, bool human, bool json) {
  return [&line, human, json](const RunProgress& p) {
    if (human) line.show(p);
    if (json) std::cout << progress_json(p) << std::endl;
    return true;
  };
}

}  // namespace scree
