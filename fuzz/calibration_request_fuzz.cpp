// The body of POST /v1/calibrations: any JSON text through parse_calibration_request, with one
// stored experiment (id 1, a valid measured deposit) and none else. Invariants: no exception;
// well-formed pointers; a normalised request xor errors; a normalised request parses again to
// itself and gives the runner its inputs (calibration_inputs) without an error.
#include "calibrations/calibration_request.hpp"
#include "fuzz_check.hpp"
#include "targets.hpp"

namespace scree::fuzz {

namespace {
nlohmann::json stored_experiment() {
  return {{"name", "fuzz"},
          {"deposit", {{"x_m", {0.1, 0.2, 0.3}}, {"cumulative_percent", {{"all", {10.0, 60.0, 100.0}}}}}},
          {"runout_m", 0.3}};
}

std::optional<nlohmann::json> lookup(std::int64_t id) {
  if (id == 1) return stored_experiment();
  return std::nullopt;
}
}  // namespace

int calibration_request(const std::uint8_t* data, std::size_t size) {
  const nlohmann::json body = parse_json(as_text(data, size));
  if (body.is_discarded()) return 0;
  const server::CalibrationRequestParse parsed = server::parse_calibration_request(body, lookup);
  check(parsed.normalised.has_value() == parsed.errors.empty(),
        "parse_calibration_request: a request and errors, or neither");
  check_pointers(parsed.errors, "parse_calibration_request");
  if (!parsed.normalised) return 0;
  const server::CalibrationRequestParse again = server::parse_calibration_request(*parsed.normalised, lookup);
  check(again.errors.empty(), "the normalised request is refused: " + format_field_errors(again.errors));
  check(again.normalised && *again.normalised == *parsed.normalised, "the normalised request normalises to another");
  try {
    (void)server::calibration_inputs(*parsed.normalised, lookup);
  } catch (const InvalidInput& e) {
    check(false, std::string("calibration_inputs refused a normalised request: ") + e.what());
  }
  return 0;
}

}  // namespace scree::fuzz
