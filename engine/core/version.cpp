#include "core/version.hpp"

#ifndef SCREE_VERSION
#define SCREE_VERSION "unknown"
#endif

namespace scree {

std::string_view scree_version() { return SCREE_VERSION; }

}  // namespace scree
