#pragma once
// Documents embedded at build time (see server/CMakeLists.txt): the OpenAPI description served at
// GET /v1/openapi.json and the experiment schema.
#include <string_view>

namespace scree::server {

std::string_view openapi_text();            // schemas/openapi.json
std::string_view experiment_schema_text();  // schemas/experiment.schema.json

}  // namespace scree::server
