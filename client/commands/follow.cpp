#include "commands/follow.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include "commands/interrupt.hpp"
#include "core/work_status.hpp"
#include "errors.hpp"

namespace scree::client {

namespace {

constexpr int kBarWidth = 24;  // cells

// Asks the server to cancel; a 409 means it ended meanwhile, and the next poll shows how.
void request_cancel(const Context& ctx, const HttpClient& client, const FollowedWork& work) {
  ctx.err << "interrupted; asking the server to cancel " << work.kind << " " << work.id << "\n";
  try {
    client.delete_json(work.resource);
  } catch (const ServerProblem& e) {
    if (e.http_status() != 409) throw;
  }
}

}  // namespace

std::string progress_bar(double fraction, int width) {
  const int filled = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * width + 0.5);
  std::string out = "[";
  for (int i = 0; i < width; ++i) out += i < filled ? '#' : '.';
  return out + "]";
}

std::optional<nlohmann::json> follow_until_final(const Context& ctx, const HttpClient& client, const FollowedWork& work,
                                                 const WaitOptions& options) {
  const bool terminal = ::isatty(STDERR_FILENO) == 1;
  const InterruptGuard guard;
  std::string last_line;
  bool cancel_sent = false;
  for (;;) {
    nlohmann::json doc = client.get_json(work.resource);
    const std::string line = work.progress_line(doc);
    if (terminal)
      ctx.err << "\r\x1b[K" << progress_bar(work.fraction(doc), kBarWidth) << " " << work.kind << " " << work.id << " "
              << line << std::flush;
    else if (line != last_line)
      ctx.err << work.kind << " " << work.id << " " << line << "\n" << std::flush;
    last_line = line;
    if (is_final_status(doc.value("status", std::string()))) {
      if (terminal) ctx.err << "\n";
      return doc;
    }
    if (interrupted() && !cancel_sent) {
      if (terminal) ctx.err << "\n";
      if (!options.cancel_on_interrupt) {
        ctx.err << "interrupted; " << work.kind << " " << work.id << " keeps running on the server ("
                << work.again_commands << ")\n";
        return std::nullopt;
      }
      request_cancel(ctx, client, work);
      cancel_sent = true;
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(options.poll_interval_s));
  }
}

}  // namespace scree::client
