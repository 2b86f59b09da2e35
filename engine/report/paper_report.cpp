#include "report/paper_report.hpp"

#include <algorithm>

#include "report/svg_text.hpp"

namespace scree::report {

namespace {

std::string number_or_dash(const nlohmann::json& document, std::string_view pointer, int decimals) {
  const auto value = number_at(document, pointer);
  return value ? svg::format_fixed(*value, decimals) : "–";
}

std::string verdict(const Finding& f) {
  if (!f.checked) return "cannot be checked";
  return f.holds ? "**holds**" : "**does not hold**";
}

void cases_table(const PaperReport& report, std::string& out) {
  out +=
      "## Cases\n\n| case | Φ_L (%) | grains at the end | grains lost | ended by | simulated time (s) | seed | "
      "result file |\n|---|---:|---:|---:|---|---:|---:|---|\n";
  for (const ResultCase& c : report.cases) {
    const auto phi = large_mass_fraction(c.document);
    const auto ended = c.document.contains("stats") && c.document["stats"].contains("ended_by") &&
                               c.document["stats"]["ended_by"].is_string()
                           ? c.document["stats"]["ended_by"].get<std::string>()
                           : std::string("–");
    out += "| " + markdown_cell(c.label) + " | " + (phi ? format_percent(100.0 * *phi) : "–") + " | " +
           number_or_dash(c.document, "/stats/particles_moving", 0) + " | " +
           number_or_dash(c.document, "/stats/particles_lost", 0) + " | " + markdown_cell(ended) + " | " +
           number_or_dash(c.document, "/stats/simulated_time_s", 2) + " | " + number_or_dash(c.document, "/seed", 0) +
           " | " + markdown_cell(c.source.empty() ? "–" : c.source) + " |\n";
  }
  out += "\n";
}

void findings_table(const PaperReport& report, std::string& out) {
  const auto holding =
      std::count_if(report.findings.begin(), report.findings.end(), [](const Finding& f) { return f.holds; });
  const auto unchecked =
      std::count_if(report.findings.begin(), report.findings.end(), [](const Finding& f) { return !f.checked; });
  out += "## Findings of the paper\n\n" + std::to_string(holding) + " of " + std::to_string(report.findings.size()) +
         " findings hold";
  if (unchecked > 0) out += " (" + std::to_string(unchecked) + " cannot be checked with these cases)";
  out += ".\n\n| # | finding | verdict | numbers |\n|---:|---|---|---|\n";
  for (std::size_t i = 0; i < report.findings.size(); ++i) {
    const Finding& f = report.findings[i];
    out += "| " + std::to_string(i + 1) + " | " + markdown_cell(f.statement) + " | " + verdict(f) + " | " +
           markdown_cell(f.detail) + " |\n";
  }
  out += "\n";
}

void runout_table(const PaperReport& report, std::string& out) {
  out +=
      "## Runout\n\nFront: the last grain connected to the main mass; x95, x99: where the cumulative mass reaches 95 % "
      "and 99 % (definitions: docs/observables.md). x = 0 is the start of the horizontal channel.\n\n"
      "| case | Φ_L (%) | front (m) | x95 (m) | x99 (m) | isolated grains | isolated mass (kg) | final α |\n"
      "|---|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const ResultCase& c : report.cases) {
    const auto phi = large_mass_fraction(c.document);
    out += "| " + markdown_cell(c.label) + " | " + (phi ? format_percent(100.0 * *phi) : "–") + " | " +
           number_or_dash(c.document, "/runout/front_x_m", 3) + " | " + number_or_dash(c.document, "/runout/x95_m", 3) +
           " | " + number_or_dash(c.document, "/runout/x99_m", 3) + " | " +
           number_or_dash(c.document, "/runout/isolated_grains", 0) + " | " +
           number_or_dash(c.document, "/runout/isolated_mass_kg", 3) + " | " +
           number_or_dash(c.document, "/segregation/alpha_mean", 3) + " |\n";
  }
  out += "\n";
}

}  // namespace

std::string markdown_cell(std::string_view text) {
  std::string cell;
  for (const char ch : text) {
    if (ch == '|')
      cell += "\\|";
    else if (ch == '\n' || ch == '\r')
      cell += ' ';
    else
      cell += ch;
  }
  return cell;
}

PaperReport make_paper_report(std::string title, std::vector<ResultCase> cases, std::vector<Experiment> measured) {
  PaperReport report;
  report.title = std::move(title);
  report.findings = check_paper_findings(cases);
  report.figures = paper_figures(cases, measured);
  report.cases = std::move(cases);
  report.measured = std::move(measured);
  return report;
}

std::string paper_report_markdown(const PaperReport& report) {
  std::string out = "# " + report.title + "\n\n";
  out += "Written by `scree-report paper` from " + std::to_string(report.cases.size()) +
         " result documents. It checks the findings of the reference study (flume experiments and DEM simulations of "
         "debris flows of large and small grains, §3, Figs. 4–7) on these runs. Φ_L is the mass fraction of the "
         "species named \"large\".\n\n";
  cases_table(report, out);
  findings_table(report, out);
  runout_table(report, out);
  if (!report.measured.empty()) {
    out += "## Measured deposits\n\n";
    for (const Experiment& e : report.measured)
      out +=
          "- " + (e.name.empty() ? std::string("(unnamed)") : e.name) +
          (e.mass_fraction_large ? ", Φ_L = " + format_percent(100.0 * *e.mass_fraction_large) + " %" : std::string()) +
          ", " + std::to_string(e.x_m.size()) + " positions" +
          (e.runout_m ? ", runout " + svg::format_fixed(*e.runout_m, 3) + " m" : std::string()) + "\n";
    out += "\n";
  }
  out += "## Figures\n\n";
  for (const NamedFigure& figure : report.figures) {
    const std::string title = svg::plain_text(figure.figure.title);
    out += "### " + title + "\n\n" + figure.caption + "\n\n![" + title + "](" + figure.file_stem + ".svg)\n\n";
  }
  return out;
}

}  // namespace scree::report
