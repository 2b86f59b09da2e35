#pragma once
// Measured flume experiments and cached comparisons with simulated results.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "store/db.hpp"
#include "store/id_page.hpp"
#include "store/work_lifecycle.hpp"

namespace scree::server {

struct ExperimentRow {
  std::int64_t id = 0;
  std::string name, lab, date;
  double runout_m = 0.0;  // measured runout (m)
  std::string document;   // the stored JSON text
  std::string created_at;
  Owner owner;
};

std::int64_t insert_experiment(Db& db, const ExperimentRow& row);
std::optional<ExperimentRow> find_experiment(Db& db, std::int64_t id);
struct ExperimentFilter : IdPage {
  std::optional<std::string> lab, owner;  // owner: the creating key's name
};
// Newest first.
std::vector<ExperimentRow> list_experiments(Db& db, const ExperimentFilter& filter);

void store_comparison(Db& db, std::int64_t job_id, std::int64_t experiment_id, const std::string& document,
                      const std::string& now);

}  // namespace scree::server
