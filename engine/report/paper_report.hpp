#pragma once
// The paper-findings report as Markdown: cases, findings table, runout table and the figures
// (referenced as SVG files next to the report).
#include <string>
#include <vector>

#include "report/paper_figures.hpp"
#include "report/paper_findings.hpp"

namespace scree::report {

struct PaperReport {
  std::string title;
  std::vector<ResultCase> cases;  // in table order
  std::vector<Finding> findings;
  std::vector<NamedFigure> figures;  // referenced as <file_stem>.svg
  std::vector<Experiment> measured;  // listed when present
};

// Cases, findings, figures for these results (the figures with the measured curves overlaid).
PaperReport make_paper_report(std::string title, std::vector<ResultCase> cases, std::vector<Experiment> measured);

// The Markdown text (deterministic: no dates or paths beyond the cases' sources).
std::string paper_report_markdown(const PaperReport& report);

// Text safe inside a Markdown table cell ('|' escaped, line breaks as spaces).
std::string markdown_cell(std::string_view text);

}  // namespace scree::report
