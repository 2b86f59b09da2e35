#include "core/command_args.hpp"

namespace scree {

CommandArgs::CommandArgs(const std::vector<std::string>& words, const ArgSpec& spec) {
  bool only_positionals = false;
  for (std::size_t i = 0; i < words.size(); ++i) {
    const std::string& w = words[i];
    if (only_positionals || w.size() < 3 || w.rfind("--", 0) != 0) {
      if (w == "--" && !only_positionals) {
        only_positionals = true;
        continue;
      }
      if (!only_positionals && w.size() > 1 && w[0] == '-' && w != "-")
        throw CommandArgsError("unknown option '" + w + "'");
      positionals_.push_back(w);
      continue;
    }
    std::string name = w.substr(2);
    std::optional<std::string> inline_value;
    if (const auto eq = name.find('='); eq != std::string::npos) {
      inline_value = name.substr(eq + 1);
      name.erase(eq);
    }
    if (spec.flags.count(name)) {
      if (inline_value) throw CommandArgsError("option --" + name + " takes no value");
      flags_.insert(name);
    } else if (spec.with_value.count(name)) {
      if (!inline_value) {
        if (i + 1 >= words.size()) throw CommandArgsError("option --" + name + " needs a value");
        inline_value = words[++i];
      }
      values_[name].push_back(*inline_value);
    } else {
      throw CommandArgsError("unknown option '--" + name + "'");
    }
  }
}

std::optional<std::string> CommandArgs::value(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end() || it->second.empty()) return std::nullopt;
  return it->second.back();
}

std::vector<std::string> CommandArgs::values(const std::string& name) const {
  const auto it = values_.find(name);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

std::optional<CommandArgs> parse_command_args(const std::vector<std::string>& words, const ArgSpec& spec,
                                              std::string& error) {
  try {
    return CommandArgs(words, spec);
  } catch (const CommandArgsError& e) {
    error = e.what();
    return std::nullopt;
  }
}

}  // namespace scree
