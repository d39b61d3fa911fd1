// The study report as one HTML page: report.md rendered for a browser, its figures shown
// in place (the PNGs beside it, each linked to its SVG), its tables as tables.
//
// It reads the Markdown that study_report writes, not Markdown at large: headings (#, ##,
// ###), paragraphs, tables (a header row, a |---| row, body rows), lists of "- " items,
// fenced code blocks, images alone on a line (![alt](file.png)), and within a line
// `code`, *emphasis* and **strong**. Everything else passes through as text, escaped.
#pragma once

#include <string>

namespace gsr::report {

// A standalone HTML page (UTF-8, no scripts, no external style sheet) for `markdown`.
std::string report_html(const std::string& markdown);

}  // namespace gsr::report
