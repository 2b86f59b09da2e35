#pragma once
// A valid experiment document for tests (two species as in examples/quick).
#include <nlohmann/json.hpp>

namespace scree::test {

nlohmann::json experiment_doc();

}  // namespace scree::test
