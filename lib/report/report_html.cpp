#include "report/report_html.hpp"

#include <algorithm>
#include <sstream>
#include <vector>

namespace gsr::report {

namespace {

std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// `code`, then **strong** and *emphasis* in the text between code spans. A marker without
// its closing partner on the line is kept as a character.
std::string emphasis(const std::string& text) {
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    const bool strong = text.compare(i, 2, "**") == 0;
    if (text[i] == '*') {
      const std::string marker = strong ? "**" : "*";
      const std::size_t end = text.find(marker, i + marker.size());
      if (end != std::string::npos && end > i + marker.size()) {
        const std::string tag = strong ? "strong" : "em";
        out += "<" + tag + ">" + escaped(text.substr(i + marker.size(), end - i - marker.size())) + "</" + tag + ">";
        i = end + marker.size();
        continue;
      }
    }
    out += escaped(std::string(1, text[i]));
    ++i;
  }
  return out;
}

std::string inline_markup(const std::string& text) {
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t open = text.find('`', i);
    const std::size_t close = open == std::string::npos ? open : text.find('`', open + 1);
    if (close == std::string::npos) {
      out += emphasis(text.substr(i));
      break;
    }
    out += emphasis(text.substr(i, open - i)) + "<code>" + escaped(text.substr(open + 1, close - open - 1)) + "</code>";
    i = close + 1;
  }
  return out;
}

bool starts_with(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

// The cells of a table row "| a | b |".
std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  std::string body = row.substr(1);
  if (!body.empty() && body.back() == '|') body.pop_back();
  std::stringstream in(body);
  std::string cell;
  while (std::getline(in, cell, '|')) {
    const std::size_t a = cell.find_first_not_of(' ');
    const std::size_t b = cell.find_last_not_of(' ');
    out.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
  }
  return out;
}

bool is_separator(const std::string& row) {
  return starts_with(row, "|") && row.find_first_not_of("|-: ") == std::string::npos;
}

// "![alt](file.png)" alone on a line: the image, linked to its SVG twin when it is a PNG.
bool image(const std::string& line, std::string& html) {
  if (!starts_with(line, "![") || line.back() != ')') return false;
  const std::size_t mid = line.find("](");
  if (mid == std::string::npos) return false;
  const std::string alt = line.substr(2, mid - 2);
  const std::string src = line.substr(mid + 2, line.size() - mid - 3);
  const std::string img = "<img src=\"" + escaped(src) + "\" alt=\"" + escaped(alt) + "\">";
  const bool png = src.size() > 4 && src.compare(src.size() - 4, 4, ".png") == 0;
  const std::string svg = png ? src.substr(0, src.size() - 4) + ".svg" : "";
  html = "<figure>" + (png ? "<a href=\"" + escaped(svg) + "\">" + img + "</a>" : img) + "</figure>\n";
  return true;
}

std::string plain_text(const std::string& markdown_line) {
  std::string out;
  for (char c : markdown_line)
    if (c != '`' && c != '*') out += c;
  return out;
}

constexpr const char* kStyle =
    "body{font-family:sans-serif;max-width:72em;margin:1em auto;padding:0 1em;line-height:1.4}"
    "table{border-collapse:collapse;margin:0.5em 0}"
    "th,td{border:1px solid #bbb;padding:0.2em 0.5em;text-align:left;vertical-align:top}"
    "th{background:#eee}tr:nth-child(even) td{background:#f7f7f7}"
    "code{background:#f2f2f2;padding:0 0.2em}pre{background:#f2f2f2;padding:0.5em;overflow-x:auto}"
    "figure{margin:0.5em 0}img{max-width:100%}";

}  // namespace

std::string report_html(const std::string& markdown) {
  std::vector<std::string> lines;
  {
    std::stringstream in(markdown);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
  }
  std::string title = "Report";
  for (const std::string& line : lines)
    if (starts_with(line, "# ")) {
      title = plain_text(line.substr(2));
      break;
    }

  std::string body;
  std::string paragraph;
  const auto end_paragraph = [&] {
    if (!paragraph.empty()) body += "<p>" + inline_markup(paragraph) + "</p>\n";
    paragraph.clear();
  };
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const std::string& line = lines[k];
    std::string html;
    if (starts_with(line, "```")) {  // fenced code, verbatim
      end_paragraph();
      body += "<pre>";
      for (++k; k < lines.size() && !starts_with(lines[k], "```"); ++k) body += escaped(lines[k]) + "\n";
      body += "</pre>\n";
    } else if (line.empty()) {
      end_paragraph();
    } else if (starts_with(line, "#")) {
      end_paragraph();
      const std::size_t level = line.find_first_not_of('#');
      const std::string tag = "h" + std::to_string(level == std::string::npos ? 1 : std::min<std::size_t>(level, 6));
      body += "<" + tag + ">" + inline_markup(line.substr(line.find_first_not_of("# "))) + "</" + tag + ">\n";
    } else if (image(line, html)) {
      end_paragraph();
      body += html;
    } else if (starts_with(line, "|") && k + 1 < lines.size() && is_separator(lines[k + 1])) {
      end_paragraph();
      body += "<table>\n<tr>";
      for (const std::string& c : cells(line)) body += "<th>" + inline_markup(c) + "</th>";
      body += "</tr>\n";
      for (k += 2; k < lines.size() && starts_with(lines[k], "|"); ++k) {
        body += "<tr>";
        for (const std::string& c : cells(lines[k])) body += "<td>" + inline_markup(c) + "</td>";
        body += "</tr>\n";
      }
      --k;
      body += "</table>\n";
    } else if (starts_with(line, "- ")) {
      end_paragraph();
      body += "<ul>\n";
      for (; k < lines.size() && starts_with(lines[k], "- "); ++k) body += "<li>" + inline_markup(lines[k].substr(2)) + "</li>\n";
      --k;
      body += "</ul>\n";
    } else {
      paragraph += (paragraph.empty() ? "" : " ") + line;
    }
  }
  end_paragraph();
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + escaped(title) +
         "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n" + body + "</body>\n</html>\n";
}

}  // namespace gsr::report
