#pragma once
// What the scree-sim commands share about bad input: reading a job spec file, and printing
// field errors on stderr as "  pointer: message" lines ("(document)" for the whole document).
#include <optional>
#include <string>

#include "core/field_error.hpp"
#include "spec/job_spec.hpp"

namespace scree::cli {

// One "  pointer: message" line per error on stderr.
void print_field_errors(const FieldErrors& errors);

// "PATH: WHAT (N problems):" on stderr, then the errors' lines.
void print_problems(const std::string& path, const std::string& what, const FieldErrors& errors);

// Reads and validates a job spec file; prints what is wrong on stderr. The spec or nullopt.
std::optional<JobSpec> load_spec(const std::string& path);

}  // namespace scree::cli
