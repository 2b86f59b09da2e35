// The version of Scree that wrote a result (CMake's PROJECT_VERSION), for result documents.
#pragma once

#include <string_view>

namespace scree {

std::string_view scree_version();

}  // namespace scree
