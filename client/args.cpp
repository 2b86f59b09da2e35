#include "args.hpp"

#include "errors.hpp"

namespace scree::client {

namespace {

CommandArgs parsed(const std::vector<std::string>& words, const ArgSpec& spec) {
  try {
    return CommandArgs(words, spec);
  } catch (const CommandArgsError& e) {
    throw UsageError(e.what());
  }
}

}  // namespace

Args::Args(const std::vector<std::string>& words, const ArgSpec& spec) : CommandArgs(parsed(words, spec)) {}

}  // namespace scree::client
