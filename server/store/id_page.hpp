#pragma once
// The page of a list read newest first and paged by id (jobs, calibrations, experiments).
#include <cstdint>
#include <optional>

namespace scree::server {

struct IdPage {
  std::optional<std::int64_t> before_id;  // cursor: only ids below this
  int limit = 50;                         // rows to read
};

}  // namespace scree::server
