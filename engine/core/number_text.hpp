#pragma once
// A number as short text for messages and scripts: printf's %g with `significant` digits
// (4 by default: "0.0115", "1.2e+05"). Locale-independent for the C locale the programs run in.
#include <cstdio>
#include <string>

namespace scree {

inline std::string number_text(double value, int significant = 4) {
  char text[40];
  std::snprintf(text, sizeof text, "%.*g", significant, value);
  return text;
}

}  // namespace scree
