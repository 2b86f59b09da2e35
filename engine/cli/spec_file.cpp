#include "cli/spec_file.hpp"

#include <fstream>
#include <iostream>
#include <sstream>

#include "spec/job_spec_json.hpp"

namespace scree::cli {

void print_field_errors(const FieldErrors& errors) {
  for (const FieldError& e : errors)
    std::cerr << "  " << (e.pointer.empty() ? "(document)" : e.pointer) << ": " << e.message << "\n";
}

void print_problems(const std::string& path, const std::string& what, const FieldErrors& errors) {
  std::cerr << path << ": " << what << " (" << errors.size() << " problem" << (errors.size() == 1 ? "" : "s") << "):\n";
  print_field_errors(errors);
}

std::optional<JobSpec> load_spec(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    std::cerr << "scree-sim: cannot read " << path << "\n";
    return std::nullopt;
  }
  std::stringstream text;
  text << in.rdbuf();
  ParseResult parsed = parse_job_spec_text(text.str());
  if (!parsed.spec) print_problems(path, "invalid job spec", parsed.errors);
  return parsed.spec;
}

}  // namespace scree::cli
