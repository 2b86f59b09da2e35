// The experiment document readers: the server's validator (POST /v1/experiments), the
// calibration workflow's reader and the report's overlay reader (one object or an array), on any
// JSON text. Invariants: no exception; well-formed pointers whose parents are in the document;
// a reader's errors and its result exclude each other; what is read has a value per bin.
#include "api/experiment_validation.hpp"
#include "calibrate/experiment.hpp"
#include "fuzz_check.hpp"
#include "report/experiment_document.hpp"
#include "targets.hpp"

namespace scree::fuzz {

int experiment(const std::uint8_t* data, std::size_t size) {
  const nlohmann::json doc = parse_json(as_text(data, size));
  if (doc.is_discarded()) return 0;
  const FieldErrors server_errors = server::validate_experiment(doc);
  check_pointers_within(server_errors, doc, "validate_experiment");

  const calibrate::ExperimentParse measured = calibrate::parse_experiment(doc);
  check(measured.experiment.has_value() == measured.errors.empty(),
        "parse_experiment: an experiment and errors, or neither");
  check_pointers_within(measured.errors, doc, "parse_experiment");
  if (measured.experiment) {
    const auto& d = measured.experiment->deposit;
    check(d.x_m.size() >= 2, "parse_experiment: fewer than 2 bins");
    for (const auto& [name, curve] : d.cumulative_percent)
      check(curve.size() == d.x_m.size(), "parse_experiment: a curve not as long as x_m");
  }

  const report::ExperimentParse overlay = report::parse_experiments(doc);
  check(overlay.errors.empty() || overlay.experiments.empty(), "parse_experiments: experiments despite errors");
  check_pointers_within(overlay.errors, doc, "parse_experiments");
  for (const report::Experiment& e : overlay.experiments)
    for (const auto& [key, values] : e.cumulative_percent)
      check(values.size() == e.x_m.size(), "parse_experiments: a curve not as long as x_m");
  return 0;
}

}  // namespace scree::fuzz
