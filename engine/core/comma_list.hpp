#pragma once
// A comma-separated list given on a command line ("--candidates a,b"): its items, empty ones
// dropped ("a,,b," -> {"a", "b"}).
#include <string>
#include <string_view>
#include <vector>

namespace scree {

inline std::vector<std::string> split_comma_list(std::string_view text) {
  std::vector<std::string> items;
  while (!text.empty()) {
    const std::size_t comma = text.find(',');
    const std::string_view item = text.substr(0, comma);
    if (!item.empty()) items.emplace_back(item);
    if (comma == std::string_view::npos) break;
    text.remove_prefix(comma + 1);
  }
  return items;
}

}  // namespace scree
