#pragma once
// The report as a document of blocks (headings, paragraphs, tables, link lists, figure places),
// kept in report.json; report.md and index.html are both rendered from those blocks.
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace smcv::analysis {

// A link inside the page: a table cell or list item that jumps to an anchor (a section's name).
nlohmann::json link(const std::string& text, const std::string& anchor);

class Document {
 public:
  // `id`: the anchor a link names (empty: none).
  Document& heading(int level, const std::string& text, const std::string& id = "");
  // `lead`: a few words set in bold before the text (empty: none).
  Document& paragraph(const std::string& text, const std::string& lead = "");
  // A paragraph set in bold: a warning the reader must not miss.
  Document& strong(const std::string& text);
  // A table with this header; the rows that follow belong to it.
  Document& table(std::vector<std::string> header);
  // One row of the last table: texts (plain, never markup) or links.
  Document& row(std::vector<nlohmann::json> cells);
  Document& links(const std::vector<std::pair<std::string, std::string>>& text_and_anchor);
  // The place of a section's figures (report.json's scenarios[i].figures of that scenario).
  Document& figures(const std::string& scenario);
  void append(const Document& other);
  const nlohmann::json& blocks() const { return blocks_; }

 private:
  nlohmann::json blocks_ = nlohmann::json::array();
};

// Markdown of the blocks (table cells with '|' escaped, figures named by their files in figures/).
std::string to_markdown(const nlohmann::json& blocks);

// One self-contained HTML page of the blocks: inline CSS, figures inlined as SVG from `report`
// (report.json), text escaped, no script and no external reference.
std::string to_html(const nlohmann::json& blocks, const nlohmann::json& report);

}  // namespace smcv::analysis
