#pragma once
// The endpoint groups; each adds its routes to the router. Handlers capture the context.
#include "api/context.hpp"
#include "http/router.hpp"

namespace scree::server {

void add_job_routes(Router& router, ApiContext& ctx);          // /v1/jobs...
void add_result_routes(Router& router, ApiContext& ctx);       // /v1/jobs/{id}/result...
void add_runout_routes(Router& router, ApiContext& ctx);       // /v1/runout
void add_experiment_routes(Router& router, ApiContext& ctx);   // /v1/experiments..., compare
void add_calibration_routes(Router& router, ApiContext& ctx);  // /v1/calibrations...
void add_system_routes(Router& router, ApiContext& ctx);       // /healthz, /metrics, /v1/openapi.json
void add_validate_routes(Router& router, ApiContext& ctx);     // /v1/jobs:validate
void add_web_routes(Router& router);                           // / and the web front-end's files

// All of the above.
Router make_router(ApiContext& ctx);

// Routes a request: 404/405, access check, the handler, DB failures as 503, metrics.
Response dispatch(const Router& router, ApiContext& ctx, Request& request);

}  // namespace scree::server
