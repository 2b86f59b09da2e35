#pragma once
// Results (the result document plus runout columns for fast queries), the series table, and
// the /v1/runout query.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "store/db.hpp"

namespace scree::server {

// Stores a job's result document and its time series rows.
void store_result(Db& db, std::int64_t job_id, const nlohmann::json& result, const std::string& now);

// The result document text of a job, or nullopt.
std::optional<std::string> find_result(Db& db, std::int64_t job_id);

struct RunoutFilter {
  std::optional<std::string> name, tag, species;
  std::optional<double> min_fraction, max_fraction;  // species mass fraction of the job, 0..1
  std::string sort_column = "job_id";                // job_id, front_x_m, x95_m or x99_m
  bool descending = true;
  int limit = 50;
  std::int64_t offset = 0;
};

struct RunoutRow {
  std::int64_t job_id = 0;
  std::string name;
  std::vector<std::string> tags;
  std::map<std::string, double> species_fraction;
  std::optional<double> front_x_m, x95_m, x99_m;
  std::string finished_at;
};

bool is_runout_sort_column(const std::string& c);
std::vector<RunoutRow> query_runout(Db& db, const RunoutFilter& filter);

}  // namespace scree::server
