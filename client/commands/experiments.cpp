// scree experiment add|list|show, scree compare.
#include "args.hpp"
#include "commands/command.hpp"
#include "errors.hpp"
#include "output.hpp"

namespace scree::client {

namespace {

// The measured deposit as a table: x_m and one column per cumulative curve.
void print_deposit(std::ostream& out, const nlohmann::json& deposit) {
  const nlohmann::json xs = deposit.value("x_m", nlohmann::json::array());
  const nlohmann::json cum = deposit.value("cumulative_percent", nlohmann::json::object());
  std::vector<std::string> header = {"X_M"};
  for (const auto& [key, v] : cum.items()) header.push_back("CUMULATIVE_" + key + "_%");
  Table table(header);
  for (std::size_t i = 0; i < xs.size(); ++i) {
    std::vector<std::string> row = {cell(xs[i], 4)};
    for (const auto& [key, v] : cum.items()) row.push_back(v.is_array() && i < v.size() ? cell(v[i], 4) : "-");
    table.add_row(row);
  }
  table.print(out);
}

}  // namespace

int cmd_experiment_add(const Context& ctx, const std::vector<std::string>& words) {
  const Args args(words, {});
  expect_positionals(args.positionals(), 1, "EXPERIMENT.json");
  const std::string path = args.positionals()[0];
  const nlohmann::json doc = nlohmann::json::parse(read_text_file(path), nullptr, false);
  if (doc.is_discarded()) throw UsageError(path + " is not valid JSON");
  const nlohmann::json created = ctx.client().post_json("/v1/experiments", doc);
  if (ctx.json)
    print_json(ctx.out, created);
  else
    ctx.out << cell_at(created, "id") << "\n";
  return exit_ok;
}

int cmd_experiment_list(const Context& ctx, const std::vector<std::string>& words) {
  const Args args(words, {{"lab", "limit"}, {}});
  expect_positionals(args.positionals(), 0, "");
  std::string query;
  for (const char* key : {"lab", "limit"})
    if (const auto v = args.value(key)) add_query(query, key, *v);
  const nlohmann::json page = ctx.client().get_json("/v1/experiments" + query);
  if (ctx.json) {
    print_json(ctx.out, page);
    return exit_ok;
  }
  Table table({"ID", "NAME", "LAB", "DATE", "RUNOUT_M"});
  for (const auto& e : page.value("items", nlohmann::json::array()))
    table.add_row(
        {cell_at(e, "id"), cell_at(e, "name"), cell_at(e, "lab"), cell_at(e, "date"), cell_at(e, "runout_m", 4)});
  table.print(ctx.out);
  return exit_ok;
}

int cmd_experiment_show(const Context& ctx, const std::vector<std::string>& words) {
  const nlohmann::json e = get_by_id(ctx, words, "experiments", "experiment ID");
  if (ctx.json) {
    print_json(ctx.out, e);
    return exit_ok;
  }
  std::string species;
  for (const auto& s : e.value("species", nlohmann::json::array()))
    species += (species.empty() ? "" : ", ") + s.value("name", std::string("?")) + " " + cell_at(s, "mass_kg") + " kg";
  print_pairs(ctx.out, {{"id", cell_at(e, "id")},
                        {"name", cell_at(e, "name")},
                        {"lab", cell_at(e, "lab")},
                        {"date", cell_at(e, "date")},
                        {"runout_m", cell_at(e, "runout_m")},
                        {"species", species.empty() ? "-" : species},
                        {"repeats", std::to_string(e.value("repeats", nlohmann::json::array()).size())},
                        {"notes", cell_at(e, "notes")}});
  ctx.out << "\n";
  print_deposit(ctx.out, e.value("deposit", nlohmann::json::object()));
  return exit_ok;
}

int cmd_compare(const Context& ctx, const std::vector<std::string>& words) {
  const Args args(words, {});
  expect_positionals(args.positionals(), 2, "JOB_ID and EXPERIMENT_ID");
  const std::string job = job_id_arg(args.positionals()[0]);
  const std::string experiment = job_id_arg(args.positionals()[1]);
  const nlohmann::json doc = ctx.client().get_json("/v1/jobs/" + job + "/compare/" + experiment);
  if (ctx.json) {
    print_json(ctx.out, doc);
    return exit_ok;
  }
  ctx.out << "job " << job << " against experiment " << experiment << "\n\n";
  Table curves({"CURVE", "RMSE_%", "L1_M", "POINTS"});
  const nlohmann::json gaps = doc.value("curves", nlohmann::json::object());  // a named value: items() refers to it
  for (const auto& [name, g] : gaps.items())
    curves.add_row({name, cell_at(g, "rmse_percent", 4), cell_at(g, "l1_m", 4), cell_at(g, "points")});
  curves.print(ctx.out);
  const nlohmann::json r = doc.value("runout", nlohmann::json::object());
  ctx.out << "\n";
  Table runout({"RUNOUT", "MEASURED_M", "SIMULATED_FRONT_X_M", "ERROR_M", "RELATIVE_ERROR"});
  runout.add_row({"front", cell_at(r, "measured_m", 4), cell_at(r, "simulated_front_x_m", 4), cell_at(r, "error_m", 4),
                  cell_at(r, "relative_error", 3)});
  runout.print(ctx.out);
  const nlohmann::json repeats = doc.value("repeats", nlohmann::json::array());
  if (!repeats.empty()) {
    ctx.out << "\n";
    Table rep({"REPEAT", "CURVE", "RMSE_%", "L1_M"});
    for (std::size_t i = 0; i < repeats.size(); ++i) {
      const nlohmann::json repeat_gaps = repeats[i].value("curves", nlohmann::json::object());
      for (const auto& [name, g] : repeat_gaps.items())
        rep.add_row({std::to_string(i + 1), name, cell_at(g, "rmse_percent", 4), cell_at(g, "l1_m", 4)});
    }
    rep.print(ctx.out);
  }
  return exit_ok;
}

}  // namespace scree::client
