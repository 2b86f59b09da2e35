#pragma once
// Command-line arguments of one `scree` command (core/command_args.hpp, as every program of the
// tree parses them); a malformed command line is a UsageError (exit 2).
#include "core/command_args.hpp"

namespace scree::client {

using scree::ArgSpec;

class Args : public CommandArgs {
 public:
  // Throws UsageError on an unknown option or a missing value.
  Args(const std::vector<std::string>& words, const ArgSpec& spec);
};

}  // namespace scree::client
