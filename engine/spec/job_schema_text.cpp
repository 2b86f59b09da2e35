// job_schema_text(): schemas/job.schema.json, embedded by CMake so that the binary can print its
// contract without the file (scree-sim schema).
#include "job_schema_text.hpp"  // generated in the build directory

#include "spec/job_spec_json.hpp"

namespace scree {

std::string_view job_schema_text() { return {spec_json::kJobSchemaText, sizeof spec_json::kJobSchemaText - 1}; }

}  // namespace scree
