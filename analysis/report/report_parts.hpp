#pragma once
// Pieces shared by the report's sections: comparison rows, gnuplot figures, number formatting.
#include <filesystem>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/report/document.hpp"
#include "core/records.hpp"

namespace smcv::analysis {

namespace fs = std::filesystem;
using nlohmann::json;

std::string read_file(const fs::path& p);

// One comparison row: suite value, thesis value (converted to the suite's unit), difference. `thesis`
// is the thesis block's object for this row, null, or the text of a thesis reference that does not
// apply ("different parameters"), which the thesis column then shows.
json row(const std::string& quantity, const std::string& unit, double suite, const core::Certified& c,
         const json& thesis, const std::string& thesis_key, double thesis_scale, json worst = nullptr);

// gnuplot -> SVG in `dir`; returns the SVG text (inlined into the HTML).
std::string plot(const fs::path& dir, const std::string& name, const std::string& script);

// One drawn curve: its title in the key (empty: none; no single quote), its gnuplot `with` clause,
// and its points.
struct Series {
  std::string title;
  std::string style = "l lw 1.5";
  std::vector<double> x, y;
};

// The series written to `dir / data`, each decimated for drawing (min_max_indices, kFigureBins
// columns) into one gnuplot index block, y at least `floor` (so a log axis takes zeros); returns the
// plot command's curve list ("'data' index 0 u 1:2 w `style` t 'title', ...").
std::string series_data(const fs::path& dir, const std::string& data, const std::vector<Series>& series,
                        double floor = -std::numeric_limits<double>::infinity());

// Named curves of (x, y) points, every one drawn with `style`: series_data.
using Curves = std::vector<std::pair<std::string, std::vector<std::pair<double, double>>>>;
std::string curves_data(const fs::path& dir, const std::string& data, const Curves& curves, double floor,
                        const std::string& style);

// A study's tightness figure: worst simulated value / bound per claim as bars on a log scale from
// `floor` (<= 1: held; far below 1: conservative); an infinite or missing ratio is drawn at the top.
using Ratios = std::vector<std::pair<std::string, double>>;
std::string tightness_figure(const fs::path& dir, const std::string& name, const Ratios& ratios, double floor);

// The ratios of Chapter 2's checks (method up to its equations, worst_ratio).
Ratios check_ratios(const json& checks);

// The ratios of a campaign summary: its properties' largest value / bound over the runs (worst_ratio).
Ratios campaign_ratios(const json& campaign);

// One paragraph of a falsification's JSON (robustness_search's search_json plus algorithm, robustness and
// parameterization when present): the searched and the random runs, their least robust and first violation.
void falsification_paragraph(Document& doc, const json& f, const std::string& lead);

// A number to 6 significant digits, "-" for null, a text as it is.
std::string fmt_num(const json& v);

// The section's parameters as a table (nested keys joined by '.', unit in the key, SI) after the line
// saying whether the thesis values belong to them (ThesisReference::summary()).
void parameters_table(Document& doc, const json& parameters, const json& thesis_reference);

// The comparison rows (row()): quantity, unit, suite, certified enclosure, thesis, difference and what
// a simulation saw (`seen_header` names it).
void comparison_table(Document& doc, const json& rows, const std::string& seen_header);

// Chapter 2's checks (MethodCheck JSON): the method, claim, equation, runs, violations, worst / bound
// and note; `what` names the first column (method, observer).
void checks_table(Document& doc, const json& checks, const std::string& what);

// A campaign's worst margin per property, with units, tolerances, its worst value / bound and run,
// and its worst robustness.
void campaign_worst_table(Document& doc, const json& campaign);

// A run's verdicts: property, outcome, margin and tolerance with their unit, the tolerance's rule.
void verdicts_table(Document& doc, const json& verdicts);

// The sup |Psi_j| bracket per joint with whether Psi_M is certified for that joint (Psi_M >= the
// certified upper end), and one sentence naming the joints where it is not.
void psi_table(Document& doc, const json& psi_bound);

}  // namespace smcv::analysis
