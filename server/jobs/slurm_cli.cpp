#include "jobs/slurm_cli.hpp"

#include <cctype>
#include <sstream>

#include "jobs/process_runner.hpp"

namespace scree::server {

namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r\n") - a + 1);
}

std::string first_line(const std::string& s) { return trim(s.substr(0, s.find('\n'))); }

std::string none_to_empty(const std::string& s) { return s == "None" || s == "(null)" ? "" : s; }

}  // namespace

std::optional<std::string> parse_sbatch_parsable(const std::string& out) {
  const std::string line = first_line(out);
  const std::string id = line.substr(0, line.find(';'));
  if (id.empty()) return std::nullopt;
  for (const char c : id)
    if (!std::isdigit(static_cast<unsigned char>(c)) && c != '_') return std::nullopt;
  return id;
}

std::map<std::string, std::string> parse_scontrol_fields(const std::string& line) {
  std::map<std::string, std::string> fields;
  std::istringstream words(line);
  for (std::string w; words >> w;) {
    const auto eq = w.find('=');
    if (eq == std::string::npos || eq == 0) continue;
    fields.emplace(w.substr(0, eq), w.substr(eq + 1));
  }
  return fields;
}

std::string base_state(const std::string& state) {
  std::string s = trim(state);
  s = s.substr(0, s.find_first_of(" +"));
  return s;
}

std::optional<SlurmJobInfo> parse_scontrol_job(const std::string& out) {
  const auto f = parse_scontrol_fields(first_line(out));
  const auto state = f.find("JobState");
  if (state == f.end()) return std::nullopt;
  SlurmJobInfo info;
  info.state = base_state(state->second);
  if (const auto it = f.find("Reason"); it != f.end()) info.reason = none_to_empty(it->second);
  if (const auto it = f.find("ExitCode"); it != f.end()) info.exit_code = it->second;
  if (const auto it = f.find("NodeList"); it != f.end()) info.nodes = none_to_empty(it->second);
  return info;
}

std::optional<SlurmJobInfo> parse_sacct_job(const std::string& out) {
  const std::string line = first_line(out);
  if (line.empty()) return std::nullopt;
  std::vector<std::string> cols;
  std::istringstream in(line);
  for (std::string c; std::getline(in, c, '|');) cols.push_back(c);
  if (cols.empty() || base_state(cols[0]).empty()) return std::nullopt;
  SlurmJobInfo info;
  info.state = base_state(cols[0]);
  if (cols.size() > 1) info.reason = none_to_empty(cols[1]);
  if (cols.size() > 2) info.exit_code = cols[2];
  if (cols.size() > 3) info.nodes = none_to_empty(cols[3]);
  return info;
}

std::string SlurmCli::program(const char* name) const {
  return options_.bin_dir.empty() ? std::string(name) : options_.bin_dir + "/" + name;
}

SlurmSubmit SlurmCli::submit(const std::vector<std::string>& sbatch_args, const std::string& script_path) const {
  std::vector<std::string> argv = {program("sbatch"), "--parsable"};
  argv.insert(argv.end(), sbatch_args.begin(), sbatch_args.end());
  argv.push_back(script_path);
  const CommandResult r = run_command(argv, options_.command_timeout_s);
  if (!r.ok()) return {"", r.describe("sbatch")};
  const auto id = parse_sbatch_parsable(r.out);
  if (!id) return {"", "sbatch printed no job id: '" + first_line(r.out) + "'"};
  return {*id, ""};
}

SlurmQuery SlurmCli::query(const std::string& job_id) const {
  const CommandResult r = run_command({program("scontrol"), "show", "job", "-o", job_id}, options_.command_timeout_s);
  if (r.ok()) {
    if (auto info = parse_scontrol_job(r.out)) return {SlurmQueryStatus::found, *info, ""};
    return {
        SlurmQueryStatus::error, {}, "scontrol show job " + job_id + ": no JobState in '" + first_line(r.out) + "'"};
  }
  const bool unknown = r.started && !r.timed_out && r.err.find("Invalid job id") != std::string::npos;
  if (!unknown) return {SlurmQueryStatus::error, {}, r.describe("scontrol show job " + job_id)};
  // slurmctld forgets finished jobs after MinJobAge; accounting (if the cluster has it) does not.
  const CommandResult a =
      run_command({program("sacct"), "-n", "-P", "-X", "-j", job_id, "-o", "State,Reason,ExitCode,NodeList"},
                  options_.command_timeout_s);
  if (a.ok())
    if (auto info = parse_sacct_job(a.out)) return {SlurmQueryStatus::found, *info, ""};
  return {SlurmQueryStatus::unknown_job, {}, "Slurm does not know job " + job_id};
}

std::optional<std::vector<std::string>> SlurmCli::active_jobs(const std::string& name,
                                                              const std::string& work_dir) const {
  const CommandResult r = run_command({program("squeue"), "-h", "-n", name, "-o", "%i|%Z"}, options_.command_timeout_s);
  if (!r.ok()) return std::nullopt;
  std::vector<std::string> ids;
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);) {
    const auto bar = line.find('|');
    if (bar != std::string::npos && trim(line.substr(bar + 1)) == work_dir) ids.push_back(trim(line.substr(0, bar)));
  }
  return ids;
}

std::string SlurmCli::cancel(const std::string& job_id) const {
  const CommandResult r = run_command({program("scancel"), job_id}, options_.command_timeout_s);
  return r.ok() ? "" : r.describe("scancel " + job_id);
}

}  // namespace scree::server
