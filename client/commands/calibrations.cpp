// scree calibrate, scree calibration status|list|cancel|wait|report.
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "args.hpp"
#include "commands/command.hpp"
#include "commands/follow.hpp"
#include "core/comma_list.hpp"
#include "errors.hpp"
#include "output.hpp"

namespace scree::client {

namespace {

long long integer_option(const Args& args, const std::string& name) {
  const std::string text = *args.value(name);
  char* end = nullptr;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size()) throw UsageError("--" + name + " must be an integer");
  return v;
}

// "running (signatures)  12/30 simulations  8 new jobs, 4 from the cache"
std::string calibration_progress_text(const nlohmann::json& c) {
  const nlohmann::json p = c.value("progress", nlohmann::json::object());
  std::string out = c.value("status", std::string("?"));
  if (c.value("status", std::string()) == "running" && p.contains("stage") && p["stage"].is_string()) {
    out += " (";
    out += p["stage"].get<std::string>();
    out += ')';
  }
  out += "  ";
  out += std::to_string(p.value("simulations_done", 0LL));
  out += '/';
  out += std::to_string(p.value("simulations_total", 0LL));
  out += " simulations  ";
  out += std::to_string(p.value("jobs_submitted", 0LL));
  out += " new jobs, ";
  out += std::to_string(p.value("cache_hits", 0LL));
  out += " from the cache";
  return out;
}

double simulations_fraction(const nlohmann::json& c) {
  const nlohmann::json p = c.value("progress", nlohmann::json::object());
  const long long done = p.value("simulations_done", 0LL), total = p.value("simulations_total", 0LL);
  return total > 0 ? static_cast<double>(done) / static_cast<double>(total) : 0.0;
}

// The verdict line: "named rolling_resistance  W1 0.102 -> 0.033 m (gap shrank)". Built by
// appending pieces ("literal" + std::string temporaries trip GCC 12's -Wrestrict).
std::string verdict_text(const nlohmann::json& v) {
  if (!v.is_object()) return "-";
  std::string out = v.value("kind", std::string("?"));
  for (const auto& e : v.value("effects", nlohmann::json::array())) {
    out += ' ';
    out += cell(e);
  }
  // A name the verdict rules refused, and the rule that refused it (docs/calibration.md).
  for (const auto& e : v.value("refused_effects", nlohmann::json::array())) {
    out += " (refused ";
    out += cell(e);
    for (const auto& r : v.value("rules", nlohmann::json::array()))
      if (r.is_object() && !r.value("passed", true)) {
        out += ": ";
        out += r.value("rule", std::string());
        break;
      }
    out += ')';
  }
  if (v.contains("seeds") && v["seeds"].is_number()) {
    out += "  seeds ";
    out += cell(v["seeds"]);
  }
  if (v.contains("w1_before_m") && v["w1_before_m"].is_number() && v.contains("w1_after_m") &&
      v["w1_after_m"].is_number()) {
    out += "  W1 ";
    out += cell(v["w1_before_m"], 3);
    out += " -> ";
    out += cell(v["w1_after_m"], 3);
    out += " m";
    if (v.contains("gap_shrank")) out += v.value("gap_shrank", false) ? " (gap shrank)" : " (gap did not shrink)";
  }
  return out;
}

// Writes the Markdown report and its SVG figures next to it.
void write_markdown(const HttpClient& client, const std::string& id, const std::string& path, std::ostream& err) {
  write_text_file(path, client.get_text("/v1/calibrations/" + id + "/report.md", "text/markdown"));
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  for (const char* file : {"report-curves.svg", "report-residual.svg"})
    write_text_file((dir / file).string(), client.get_text("/v1/calibrations/" + id + "/" + file, "image/svg+xml"));
  err << "wrote " << path << " (figures report-curves.svg, report-residual.svg next to it)\n";
}

struct Outputs {
  std::optional<std::string> report_json, report_md;
};

void print_summary(const Context& ctx, const nlohmann::json& c) {
  if (ctx.json) {
    print_json(ctx.out, c);
    return;
  }
  const std::string status = c.value("status", std::string());
  ctx.out << "calibration " << cell_at(c, "id") << " " << status;
  if (status == "succeeded") ctx.out << ": " << verdict_text(c.value("verdict", nlohmann::json()));
  if (c.contains("error") && c["error"].is_string()) ctx.out << ": " << c["error"].get<std::string>();
  ctx.out << "\n";
}

int follow(const Context& ctx, const std::string& id, bool cancel_on_interrupt, const Outputs& outputs) {
  const HttpClient client = ctx.client();
  const FollowedWork work{"calibration",
                          id,
                          "/v1/calibrations/" + id,
                          "scree calibration wait " + id + ", scree calibration cancel " + id,
                          calibration_progress_text,
                          simulations_fraction};
  WaitOptions options;
  options.cancel_on_interrupt = cancel_on_interrupt;
  const std::optional<nlohmann::json> followed = follow_until_final(ctx, client, work, options);
  if (!followed) return 130;
  const nlohmann::json& c = *followed;
  const bool ok = c.value("status", std::string()) == "succeeded";
  if (ok && outputs.report_json) {
    write_text_file(*outputs.report_json, client.get_text("/v1/calibrations/" + id + "/report", "application/json"));
    ctx.err << "wrote " << *outputs.report_json << "\n";
  }
  if (ok && outputs.report_md) write_markdown(client, id, *outputs.report_md, ctx.err);
  print_summary(ctx, c);
  return ok ? exit_ok : exit_job_failed;
}

std::string experiment_arg(const Context& ctx, const std::string& text) {
  if (!text.empty() && text.find_first_not_of("0123456789") == std::string::npos) return job_id_arg(text);
  // A file: store it first.
  const nlohmann::json doc = nlohmann::json::parse(read_text_file(text), nullptr, false);
  if (doc.is_discarded())
    throw UsageError(text + " is not valid JSON (an experiment document, or give an experiment id)");
  const nlohmann::json created = ctx.client().post_json("/v1/experiments", doc);
  const std::string id = std::to_string(created.value("id", 0LL));
  ctx.err << "experiment " << id << " added from " << text << "\n";
  return id;
}

Outputs outputs_of(const Args& args) { return {args.value("out"), args.value("report-md")}; }

// A job spec file as JSON; UsageError when it is not JSON.
nlohmann::json base_spec_file(const std::string& path) {
  const nlohmann::json base = nlohmann::json::parse(read_text_file(path), nullptr, false);
  if (base.is_discarded()) throw UsageError(path + " is not valid JSON (scree validate " + path + " shows where)");
  return base;
}

}  // namespace

int cmd_calibrate(const Context& ctx, const std::vector<std::string>& words) {
  const Args args(words, {{"base", "candidates", "seeds", "name", "design-levels", "existing-levels", "probe-multiples",
                           "out", "report-md"},
                          {"wait", "cancel-on-interrupt"}});
  // EXPERIMENT [EXPERIMENT2 ...], each with its --base in order: more than one is a joint fit.
  const std::vector<std::string>& experiments = args.positionals();
  const std::vector<std::string> bases = args.values("base");
  if (experiments.empty()) throw UsageError("expected EXPERIMENT (an experiment id or an experiment file)");
  if (bases.empty()) throw UsageError("--base JOB.json is required");
  if (bases.size() != experiments.size())
    throw UsageError("every EXPERIMENT needs its --base, in order (got " + std::to_string(experiments.size()) +
                     " experiments and " + std::to_string(bases.size()) + " --base)");
  nlohmann::json body = {{"base", base_spec_file(bases[0])}};
  if (const auto c = args.value("candidates")) body["candidates"] = split_comma_list(*c);
  if (args.value("seeds")) body["seeds"] = integer_option(args, "seeds");
  if (args.value("design-levels")) body["design_levels"] = integer_option(args, "design-levels");
  if (args.value("existing-levels")) body["existing_levels"] = integer_option(args, "existing-levels");
  if (const auto m = args.value("probe-multiples")) {
    nlohmann::json list = nlohmann::json::array();
    for (const std::string& item : split_comma_list(*m)) {
      char* end = nullptr;
      const double v = std::strtod(item.c_str(), &end);
      if (end != item.c_str() + item.size()) throw UsageError("--probe-multiples must be numbers separated by commas");
      list.push_back(v);
    }
    body["probe_multiples"] = list;
  }
  if (const auto n = args.value("name")) body["name"] = *n;
  body["experiment_id"] = std::stoll(experiment_arg(ctx, experiments[0]));
  for (std::size_t k = 1; k < experiments.size(); ++k)
    body["joint"].push_back(
        {{"experiment_id", std::stoll(experiment_arg(ctx, experiments[k]))}, {"base", base_spec_file(bases[k])}});
  const nlohmann::json c = ctx.client().post_json("/v1/calibrations", body);
  const std::string id = std::to_string(c.value("id", 0LL));
  const Outputs outputs = outputs_of(args);
  if (!args.flag("wait") && !outputs.report_json && !outputs.report_md) {
    print_created(ctx, c);
    return exit_ok;
  }
  if (!ctx.json) ctx.out << id << "\n" << std::flush;
  return follow(ctx, id, args.flag("cancel-on-interrupt"), outputs);
}

int cmd_calibration_wait(const Context& ctx, const std::vector<std::string>& words) {
  const Args args(words, {{"out", "report-md"}, {"cancel-on-interrupt"}});
  expect_positionals(args.positionals(), 1, "calibration ID");
  return follow(ctx, job_id_arg(args.positionals()[0]), args.flag("cancel-on-interrupt"), outputs_of(args));
}

int cmd_calibration_status(const Context& ctx, const std::vector<std::string>& words) {
  const nlohmann::json c = get_by_id(ctx, words, "calibrations", "calibration ID");
  if (ctx.json) {
    print_json(ctx.out, c);
  } else {
    const nlohmann::json p = c.value("progress", nlohmann::json::object());
    print_pairs(ctx.out, {{"id", cell_at(c, "id")},
                          {"name", cell_at(c, "name")},
                          {"experiment_id", cell_at(c, "experiment_id")},
                          {"status", cell_at(c, "status")},
                          {"progress", calibration_progress_text(c)},
                          {"stage", cell_at(p, "stage")},
                          {"verdict", verdict_text(c.value("verdict", nlohmann::json()))},
                          {"attempts", cell_at(c, "attempts")},
                          {"created_at", cell_at(c, "created_at")},
                          {"started_at", cell_at(c, "started_at")},
                          {"finished_at", cell_at(c, "finished_at")},
                          {"error", cell_at(c, "error")}});
  }
  return status_exit_code(c);
}

int cmd_calibration_list(const Context& ctx, const std::vector<std::string>& words) {
  const Args args(words, {{"status", "experiment", "limit"}, {}});
  expect_positionals(args.positionals(), 0, "");
  std::string query;
  if (const auto v = args.value("status")) add_query(query, "status", *v);
  if (const auto v = args.value("experiment")) add_query(query, "experiment_id", *v);
  if (const auto v = args.value("limit")) add_query(query, "limit", *v);
  const nlohmann::json page = ctx.client().get_json("/v1/calibrations" + query);
  if (ctx.json) {
    print_json(ctx.out, page);
    return exit_ok;
  }
  Table table({"ID", "NAME", "EXPERIMENT", "STATUS", "SIMULATIONS", "VERDICT", "CREATED"});
  for (const auto& c : page.value("items", nlohmann::json::array())) {
    const nlohmann::json p = c.value("progress", nlohmann::json::object());
    table.add_row(
        {cell_at(c, "id"), cell_at(c, "name"), cell_at(c, "experiment_id"), cell_at(c, "status"),
         std::to_string(p.value("simulations_done", 0LL)) + "/" + std::to_string(p.value("simulations_total", 0LL)),
         verdict_text(c.value("verdict", nlohmann::json())), cell_at(c, "created_at")});
  }
  table.print(ctx.out);
  note_more_pages(ctx, page, "calibrations");
  return exit_ok;
}

int cmd_calibration_cancel(const Context& ctx, const std::vector<std::string>& words) {
  const Args args(words, {});
  expect_positionals(args.positionals(), 1, "calibration ID");
  const nlohmann::json c = ctx.client().delete_json("/v1/calibrations/" + job_id_arg(args.positionals()[0]));
  print_cancel_answer(ctx, "calibration", c);
  return exit_ok;
}

int cmd_calibration_report(const Context& ctx, const std::vector<std::string>& words) {
  const Args args(words, {{"format", "out"}, {}});
  expect_positionals(args.positionals(), 1, "calibration ID");
  const std::string id = job_id_arg(args.positionals()[0]);
  const std::string format = args.value("format").value_or("json");
  if (format != "json" && format != "md") throw UsageError("--format must be json or md");
  const HttpClient client = ctx.client();
  if (format == "md" && args.value("out")) {
    write_markdown(client, id, *args.value("out"), ctx.err);
    return exit_ok;
  }
  const std::string text = format == "md" ? client.get_text("/v1/calibrations/" + id + "/report.md", "text/markdown")
                                          : client.get_text("/v1/calibrations/" + id + "/report", "application/json");
  if (const auto out = args.value("out")) {
    write_text_file(*out, text);
    ctx.err << "wrote " << *out << "\n";
  } else {
    ctx.out << text;
    if (!text.empty() && text.back() != '\n') ctx.out << "\n";
  }
  return exit_ok;
}

}  // namespace scree::client
