#pragma once
// Test harness for scree-server: a temporary directory and a real server process on port 0 (from
// tests/support), a small blocking HTTP client (Boost.Beast), plus tiny job specs that finish in
// about a second.
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/server_process.hpp"
#include "support/temp_dir.hpp"

namespace scree::server::test {

using ::scree::test::run_server_to_exit;
using ::scree::test::ServerConfig;
using ::scree::test::ServerProcess;
using ::scree::test::TempDir;

struct HttpReply {
  int status = 0;
  std::map<std::string, std::string> headers;  // lower-case names
  std::string body;
  nlohmann::json json() const { return nlohmann::json::parse(body); }
  std::string header(const std::string& name) const {
    const auto it = headers.find(name);
    return it == headers.end() ? "" : it->second;
  }
};

HttpReply http(int port, const std::string& method, const std::string& target, const std::string& body = "",
               const std::map<std::string, std::string>& headers = {});
HttpReply post_json(int port, const std::string& target, const nlohmann::json& body,
                    std::map<std::string, std::string> headers = {});

// examples/quick/phi_33.json shortened: end_time_s, settle 0.2 s; name and tags replaced.
nlohmann::json tiny_spec(const std::string& name, const std::vector<std::string>& tags = {}, double end_time_s = 0.3,
                         double large_mass_kg = 1.0);

// tiny_spec that flows for the whole end_time_s: its at-rest test starts only then
// (run.at_rest.min_time_s), so a fast machine cannot end the run early, e.g. before a test kills it.
nlohmann::json tiny_spec_flowing(const std::string& name, double end_time_s);

// A stand-in for scree-sim in DIR that runs until it is killed and uses no CPU, and ignores
// SIGTERM (each stop of a run takes the server's --kill-grace-s): for tests of the server's own
// behaviour while runs are in progress.
std::string sleeping_sim(const TempDir& dir);

// Polls GET /v1/jobs/{id} until its status is one of `statuses` (or timeout_s passes); the last job.
nlohmann::json wait_for_status(int port, long long id, const std::vector<std::string>& statuses,
                               double timeout_s = 30.0);

}  // namespace scree::server::test
