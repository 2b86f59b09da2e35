#pragma once
// A valid experiment document for tests (two species as in examples/quick): tests/support's.
#include "support/experiment_doc.hpp"

namespace scree::server::test {

using ::scree::test::experiment_doc;

}  // namespace scree::server::test
