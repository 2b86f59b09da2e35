// scree-report: reports on result documents.
//   scree-report paper --out DIR [--experiment EXP.json]... [--title T] R1.json R2.json ...
// writes DIR/report.md (cases, the paper's findings, runout table, figures) and DIR/*.svg.
// Exit codes: 0 success, 2 usage or invalid input (errors on stderr), 1 cannot write the output.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/command_args.hpp"
#include "report/paper_report.hpp"

namespace {

using namespace scree::report;
using scree::ArgSpec, scree::CommandArgs, scree::CommandArgsError;

constexpr int kExitOk = 0, kExitFailed = 1, kExitInvalid = 2;

const char* kUsage =
    "usage:\n"
    "  scree-report paper --out DIR [--experiment EXP.json]... [--title T] RESULT.json...\n"
    "\n"
    "  paper   check the reference study's findings on the runs and plot its figures:\n"
    "          writes DIR/report.md and one SVG per figure into DIR\n"
    "\n"
    "  --out DIR          output folder (created when missing)\n"
    "  --experiment FILE  measured deposits to overlay (one object or an array; repeatable)\n"
    "  --title T          report title (default: \"Paper findings\")\n"
    "exit codes: 0 success, 2 usage or invalid input, 1 cannot write the output\n";

int usage_error(const std::string& message) {
  std::cerr << "scree-report: " << message << "\n\n" << kUsage;
  return kExitInvalid;
}

std::optional<nlohmann::json> read_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    std::cerr << "scree-report: cannot read " << path << "\n";
    return std::nullopt;
  }
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json document = nlohmann::json::parse(text.str(), nullptr, false);
  if (document.is_discarded()) {
    std::cerr << "scree-report: " << path << " is not valid JSON\n";
    return std::nullopt;
  }
  return document;
}

bool write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) std::cerr << "scree-report: cannot write " << path.string() << "\n";
  return static_cast<bool>(out);
}

int cmd_paper(const std::vector<std::string>& args) {
  std::string out_dir, title = "Paper findings";
  std::vector<std::string> result_paths, experiment_paths;
  try {
    const CommandArgs a(args, ArgSpec{{"out", "experiment", "title"}, {}});
    out_dir = a.value("out").value_or("");
    title = a.value("title").value_or(title);
    experiment_paths = a.values("experiment");
    result_paths = a.positionals();
  } catch (const CommandArgsError& e) {
    return usage_error(e.what());
  }
  if (out_dir.empty()) return usage_error("paper needs --out DIR");
  if (result_paths.empty()) return usage_error("paper needs at least one RESULT.json");

  std::vector<nlohmann::json> results;
  std::vector<std::string> sources;
  for (const std::string& path : result_paths) {
    auto document = read_json(path);
    if (!document) return kExitInvalid;
    if (!document->is_object() || !document->contains("series") || !document->contains("deposit")) {
      std::cerr << "scree-report: " << path << " is not a result document (no series or deposit)\n";
      return kExitInvalid;
    }
    results.push_back(std::move(*document));
    sources.push_back(std::filesystem::path(path).filename().string());
  }
  std::vector<Experiment> measured;
  for (const std::string& path : experiment_paths) {
    const auto document = read_json(path);
    if (!document) return kExitInvalid;
    ExperimentParse parsed = parse_experiments(*document);
    if (!parsed.errors.empty()) {
      std::cerr << path << ": invalid experiment document:\n";
      for (const auto& e : parsed.errors)
        std::cerr << "  " << (e.pointer.empty() ? "(document)" : e.pointer) << ": " << e.message << "\n";
      return kExitInvalid;
    }
    for (Experiment& e : parsed.experiments) measured.push_back(std::move(e));
  }

  const PaperReport report = make_paper_report(title, make_cases(std::move(results), sources), std::move(measured));
  std::error_code error;
  std::filesystem::create_directories(out_dir, error);
  if (error) {
    std::cerr << "scree-report: cannot create " << out_dir << ": " << error.message() << "\n";
    return kExitFailed;
  }
  const std::filesystem::path dir(out_dir);
  for (const NamedFigure& figure : report.figures)
    if (!write_file(dir / (figure.file_stem + ".svg"), scree::svg::render_svg(figure.figure))) return kExitFailed;
  if (!write_file(dir / "report.md", paper_report_markdown(report))) return kExitFailed;
  for (const Finding& f : report.findings)
    std::cout << (f.checked ? (f.holds ? "holds     " : "fails     ") : "unchecked ") << f.id << ": " << f.detail
              << "\n";
  std::cout << "scree-report: wrote " << (dir / "report.md").string() << " and " << report.figures.size()
            << " figures\n";
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << kUsage;
    return args.empty() ? kExitInvalid : kExitOk;
  }
  if (args[0] == "paper") return cmd_paper({args.begin() + 1, args.end()});
  return usage_error("unknown command " + args[0]);
}
