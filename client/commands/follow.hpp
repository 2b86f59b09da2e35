#pragma once
// Following stored work (a job or a calibration) until it reaches a final state: polls its
// resource, shows progress on stderr (a live bar on a terminal, each changed line otherwise)
// and handles Ctrl-C, leaving the work running or asking the server to cancel it.
#include <functional>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "commands/command.hpp"

namespace scree::client {

struct WaitOptions {
  bool cancel_on_interrupt = false;  // Ctrl-C asks the server to cancel the work
  double poll_interval_s = 0.25;     // between polls (s)
};

struct FollowedWork {
  std::string kind;  // "job", "calibration": how messages name it
  std::string id;
  std::string resource;        // "/v1/jobs/7": polled with GET, cancelled with DELETE
  std::string again_commands;  // "scree wait 7, scree cancel 7": shown when left running
  std::function<std::string(const nlohmann::json&)> progress_line;  // one line of progress
  std::function<double(const nlohmann::json&)> fraction;            // done, 0..1, for the bar
};

// The work's final document; nullopt when Ctrl-C left it running (the caller exits 130).
std::optional<nlohmann::json> follow_until_final(const Context& ctx, const HttpClient& client, const FollowedWork& work,
                                                 const WaitOptions& options);

// "[#####.....]": `fraction` (0..1) of `width` cells filled.
std::string progress_bar(double fraction, int width);

}  // namespace scree::client
