#pragma once
// A minimal well-formedness check for the SVG the plot library writes: balanced tags, quoted
// attributes, no raw '<' or stray '&' in text. Not a general XML parser.
#include <string>
#include <string_view>
#include <vector>

namespace scree::test {

struct XmlCheck {
  bool ok = true;
  std::string problem;       // first problem found
  std::string root;          // name of the root element
  std::size_t elements = 0;  // number of elements
};

inline bool valid_entity(std::string_view text, std::size_t at) {
  for (const std::string_view entity : {"&amp;", "&lt;", "&gt;", "&quot;", "&apos;"})
    if (text.substr(at, entity.size()) == entity) return true;
  return false;
}

inline XmlCheck check_xml(std::string_view text) {
  XmlCheck check;
  std::vector<std::string> open;
  auto fail = [&](std::string problem) {
    check.ok = false;
    check.problem = std::move(problem);
    return check;
  };
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c == '&') {
      if (!valid_entity(text, i)) return fail("stray & at " + std::to_string(i));
      ++i;
      continue;
    }
    if (c == '>') return fail("stray > at " + std::to_string(i));
    if (c != '<') {
      ++i;
      continue;
    }
    if (text.substr(i, 2) == "<?") {
      const std::size_t end = text.find("?>", i);
      if (end == std::string_view::npos) return fail("unterminated <?");
      i = end + 2;
      continue;
    }
    const bool closing = text.substr(i, 2) == "</";
    std::size_t j = i + (closing ? 2 : 1);
    const std::size_t name_start = j;
    while (j < text.size() && text[j] != ' ' && text[j] != '>' && text[j] != '/' && text[j] != '\n') ++j;
    const std::string name(text.substr(name_start, j - name_start));
    if (name.empty()) return fail("empty tag name at " + std::to_string(i));
    bool self_closing = false;
    while (j < text.size() && text[j] != '>') {
      if (text[j] == '"') {
        const std::size_t end = text.find('"', j + 1);
        if (end == std::string_view::npos) return fail("unterminated attribute in <" + name);
        const std::string_view value = text.substr(j + 1, end - j - 1);
        if (value.find('<') != std::string_view::npos) return fail("raw < in an attribute of <" + name);
        for (std::size_t k = 0; k < value.size(); ++k)
          if (value[k] == '&' && !valid_entity(value, k)) return fail("stray & in an attribute of <" + name);
        j = end + 1;
        continue;
      }
      if (text[j] == '<') return fail("< inside the tag <" + name);
      if (text[j] == '/' && j + 1 < text.size() && text[j + 1] == '>') self_closing = true;
      ++j;
    }
    if (j >= text.size()) return fail("unterminated tag <" + name);
    if (closing) {
      if (open.empty() || open.back() != name)
        return fail("</" + name + "> does not close <" + (open.empty() ? "" : open.back()) + ">");
      open.pop_back();
    } else {
      ++check.elements;
      if (check.root.empty())
        check.root = name;
      else if (open.empty())
        return fail("second root element <" + name + ">");
      if (!self_closing) open.push_back(name);
    }
    i = j + 1;
  }
  if (!open.empty()) return fail("unclosed <" + open.back() + ">");
  return check;
}

}  // namespace scree::test
