#pragma once
// Command-line arguments of one program or subcommand: positionals and --options (with a value,
// repeatable, or flags), "--opt value" and "--opt=value" alike, "--" ends the options. Every
// program of the tree parses its command line with this (scree, scree-sim, scree-server).
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace scree {

struct ArgSpec {
  std::set<std::string> with_value;  // option names (without "--") that take a value
  std::set<std::string> flags;       // option names that take none
};

// An unknown option, a value missing or given to a flag: the message names the option.
struct CommandArgsError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

class CommandArgs {
 public:
  // Throws CommandArgsError.
  CommandArgs(const std::vector<std::string>& words, const ArgSpec& spec);

  const std::vector<std::string>& positionals() const { return positionals_; }
  bool flag(const std::string& name) const { return flags_.count(name) > 0; }
  bool has(const std::string& name) const { return values_.count(name) > 0; }
  std::optional<std::string> value(const std::string& name) const;  // the last one given
  std::vector<std::string> values(const std::string& name) const;   // every one, in order

 private:
  std::vector<std::string> positionals_;
  std::set<std::string> flags_;
  std::map<std::string, std::vector<std::string>> values_;
};

// The parsed arguments, or nullopt with the reason in `error` (for callers that report usage
// errors as messages rather than exceptions).
std::optional<CommandArgs> parse_command_args(const std::vector<std::string>& words, const ArgSpec& spec,
                                              std::string& error);

}  // namespace scree
