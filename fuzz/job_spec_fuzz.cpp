// The job spec's reader: any text through parse_job_spec_text (JSON parse, schema checks,
// cross-field rules, defaults). Invariants: errors xor a spec; well-formed pointers; a spec read
// back from its full document (to_json) is the same spec, and that document is valid JSON text.
#include "fuzz_check.hpp"
#include "spec/job_spec_json.hpp"
#include "targets.hpp"

namespace scree::fuzz {

int job_spec(const std::uint8_t* data, std::size_t size) {
  const ParseResult parsed = parse_job_spec_text(as_text(data, size));
  check(parsed.spec.has_value() == parsed.errors.empty(), "parse_job_spec_text: a spec and errors, or neither");
  check_pointers(parsed.errors, "parse_job_spec_text");
  if (!parsed.spec) return 0;
  const nlohmann::json doc = to_json(*parsed.spec);
  const ParseResult again = parse_job_spec(doc);
  check(again.errors.empty(), "parse_job_spec(to_json(spec)) refused: " + format_field_errors(again.errors));
  check(again.spec && *again.spec == *parsed.spec, "parse_job_spec(to_json(spec)) is another spec");
  const ParseResult from_text = parse_job_spec_text(doc.dump());
  check(from_text.spec && *from_text.spec == *parsed.spec, "the dumped full document reads back as another spec");
  return 0;
}

}  // namespace scree::fuzz
