#include "analysis/report/document.hpp"

#include <stdexcept>

#include <fmt/format.h>

namespace smcv::analysis {

using nlohmann::json;

json link(const std::string& text, const std::string& anchor) { return {{"text", text}, {"href", "#" + anchor}}; }

Document& Document::heading(int level, const std::string& text, const std::string& id) {
  blocks_.push_back({{"type", "heading"}, {"level", level}, {"text", text}, {"id", id}});
  return *this;
}

Document& Document::paragraph(const std::string& text, const std::string& lead) {
  blocks_.push_back({{"type", "paragraph"}, {"text", text}});
  if (!lead.empty()) blocks_.back()["lead"] = lead;
  return *this;
}

Document& Document::strong(const std::string& text) {
  blocks_.push_back({{"type", "paragraph"}, {"text", text}, {"strong", true}});
  return *this;
}

Document& Document::table(std::vector<std::string> header) {
  blocks_.push_back({{"type", "table"}, {"header", std::move(header)}, {"rows", json::array()}});
  return *this;
}

Document& Document::row(std::vector<json> cells) {
  if (blocks_.empty() || blocks_.back()["type"] != "table") throw std::logic_error("Document::row without a table");
  if (cells.size() != blocks_.back()["header"].size())
    throw std::logic_error(fmt::format("Document::row: {} cells for {} columns", cells.size(), blocks_.back()["header"].size()));
  blocks_.back()["rows"].push_back(std::move(cells));
  return *this;
}

Document& Document::links(const std::vector<std::pair<std::string, std::string>>& items) {
  json list = json::array();
  for (const auto& [text, anchor] : items) list.push_back(link(text, anchor));
  blocks_.push_back({{"type", "links"}, {"items", list}});
  return *this;
}

Document& Document::figures(const std::string& scenario) {
  blocks_.push_back({{"type", "figures"}, {"scenario", scenario}});
  return *this;
}

void Document::append(const Document& other) {
  for (const auto& b : other.blocks_) blocks_.push_back(b);
}

namespace {

std::string md_escape_cell(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string md_cell(const json& c) {
  if (c.is_string()) return md_escape_cell(c.get<std::string>());
  return fmt::format("[{}]({})", md_escape_cell(c.at("text").get<std::string>()), c.at("href").get<std::string>());
}

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else if (c == '\'') o += "&#39;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

std::string html_cell(const json& c) {
  if (c.is_string()) return escape(c.get<std::string>());
  return fmt::format("<a href='{}'>{}</a>", escape(c.at("href").get<std::string>()), escape(c.at("text").get<std::string>()));
}

const json* figures_of(const json& report, const std::string& scenario) {
  for (const auto& sec : report.at("scenarios"))
    if (sec.value("scenario", "") == scenario && sec.contains("figures")) return &sec["figures"];
  return nullptr;
}

}  // namespace

std::string to_markdown(const json& blocks) {
  std::string md;
  for (const auto& b : blocks) {
    const std::string type = b.at("type");
    if (type == "heading") {
      md += fmt::format("{} {}\n\n", std::string(b.at("level").get<std::size_t>(), '#'), b.at("text").get<std::string>());
    } else if (type == "paragraph") {
      const std::string text = b.at("text").get<std::string>(), lead = b.value("lead", "");
      md += b.value("strong", false) ? fmt::format("**{}**\n\n", text)
                                     : fmt::format("{}{}\n\n", lead.empty() ? "" : fmt::format("**{}** ", lead), text);
    } else if (type == "table") {
      std::string head = "|", rule = "|";
      for (const auto& h : b.at("header")) head += fmt::format(" {} |", md_escape_cell(h.get<std::string>())), rule += "---|";
      md += fmt::format("{}\n{}\n", head, rule);
      for (const auto& r : b.at("rows")) {
        md += "|";
        for (const auto& c : r) md += fmt::format(" {} |", md_cell(c));
        md += "\n";
      }
      md += "\n";
    } else if (type == "links") {
      for (const auto& item : b.at("items")) md += fmt::format("- {}\n", md_cell(item));
      md += "\n";
    } else if (type == "figures") {
      md += fmt::format("Figures of {}: see figures/ and index.html.\n\n", b.at("scenario").get<std::string>());
    }
  }
  return md;
}

std::string to_html(const json& blocks, const json& report) {
  std::string body;
  for (const auto& b : blocks) {
    const std::string type = b.at("type");
    if (type == "heading") {
      const int level = b.at("level").get<int>();
      const std::string id = b.value("id", "");
      body += fmt::format("<h{}{}>{}</h{}>\n", level, id.empty() ? "" : " id='" + escape(id) + "'",
                          escape(b.at("text").get<std::string>()), level);
    } else if (type == "paragraph") {
      const std::string text = escape(b.at("text").get<std::string>()), lead = escape(b.value("lead", ""));
      body += b.value("strong", false) ? fmt::format("<p><strong>{}</strong></p>\n", text)
                                       : fmt::format("<p>{}{}</p>\n", lead.empty() ? "" : fmt::format("<strong>{}</strong> ", lead), text);
    } else if (type == "table") {
      body += "<table><thead><tr>";
      for (const auto& h : b.at("header")) body += fmt::format("<th>{}</th>", escape(h.get<std::string>()));
      body += "</tr></thead><tbody>\n";
      for (const auto& r : b.at("rows")) {
        body += "<tr>";
        for (const auto& c : r) body += fmt::format("<td>{}</td>", html_cell(c));
        body += "</tr>\n";
      }
      body += "</tbody></table>\n";
    } else if (type == "links") {
      body += "<ul>";
      for (const auto& item : b.at("items")) body += fmt::format("<li>{}</li>", html_cell(item));
      body += "</ul>\n";
    } else if (type == "figures") {
      if (const json* figs = figures_of(report, b.at("scenario").get<std::string>()))
        for (const auto& [name, svg] : figs->items()) body += fmt::format("<div class='fig'>{}</div>\n", svg.get<std::string>());
    }
  }
  return "<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'><title>smcverify bound report</title>"
         "<style>body{font-family:sans-serif;max-width:1100px;margin:auto;padding:0 1em}table{border-collapse:collapse;margin:.5em 0}"
         "td,th{border:1px solid #ccc;padding:2px 6px;font-size:90%;text-align:left}th{background:#f3f3f3}"
         ".fig svg{max-width:100%;height:auto}.fig{break-inside:avoid}"
         "@media print{body{max-width:none}a{color:inherit}}</style></head><body>\n" + body + "</body></html>\n";
}

}  // namespace smcv::analysis
