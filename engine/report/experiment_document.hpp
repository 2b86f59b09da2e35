#pragma once
// Measured deposits to overlay on the simulated ones (the paper's Fig. 4 symbols), read from
// experiment documents (schemas/experiment.schema.json), one object or an array of them. Only
// the fields the figures use are read (others are left to schema validation):
//   name                              legend text
//   species[].{name, mass_kg}         Φ_L = mass of "large" / total: pairs it with a simulated case
//   deposit.x_m                       right edges of the measuring bins (m)
//   deposit.cumulative_percent.<key>  "all" and per species, one value (%) per x_m (null: missing)
//   runout_m                          measured runout (m), shown on the runout figure
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/field_error.hpp"
#include "report/svg_plot.hpp"

namespace scree::report {

struct Experiment {
  std::string name;
  std::optional<double> mass_fraction_large;              // Φ_L (0..1), from species masses
  std::optional<double> runout_m;                         // measured runout (m)
  std::vector<double> x_m;                                // (m)
  std::map<std::string, svg::Values> cumulative_percent;  // key "all" or a species name (%)
};

struct ExperimentParse {
  std::vector<Experiment> experiments;  // empty when there are errors
  FieldErrors errors;                   // JSON pointers into the document
};

// Reads one experiment object or an array of them; every problem is reported.
ExperimentParse parse_experiments(const nlohmann::json& document);

}  // namespace scree::report
