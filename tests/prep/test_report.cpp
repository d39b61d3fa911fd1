#include <doctest/doctest.h>

#include <cmath>

#include "report/packing_table.hpp"
#include "report/report_html.hpp"

TEST_CASE("report: mean and standard error over samples") {
  const auto m = gsr::report::mean_error({1.0, 2.0, 3.0, 4.0});
  CHECK(m.mean == 2.5);
  // sample standard deviation sqrt(5/3), divided by sqrt(4)
  CHECK(m.error == doctest::Approx(std::sqrt(5.0 / 3.0) / 2.0).epsilon(1e-15));
  CHECK(gsr::report::mean_error({7.0}).error == 0.0);
  CHECK(gsr::report::mean_error({}).mean == 0.0);
}

TEST_CASE("report: the HTML page renders the report's Markdown") {
  const std::string md =
      "# Report: run `x`\n\nWorkflow file `/tmp/x.yaml` (its name key: `paper`), a <b> & \"c\".\n"
      "*Italic* and **bold**, 2 * 3.\n\n## Table\n\n| quantity | value |\n|---|---|\n| phi | 0.82 +- 0.01 |\n"
      "| Z | 3.4 |\n\n- first\n- second\n\n![figure 6](figure6.png)\n\n```\n<raw> `kept`\n```\n";
  const std::string html = gsr::report::report_html(md);
  const auto has = [&](const std::string& s) { return html.find(s) != std::string::npos; };
  CHECK(has("<title>Report: run x</title>"));
  CHECK(has("<h1>Report: run <code>x</code></h1>"));
  CHECK(has("<p>Workflow file <code>/tmp/x.yaml</code> (its name key: <code>paper</code>), a &lt;b&gt; &amp; &quot;c&quot;. "
            "<em>Italic</em> and <strong>bold</strong>, 2 * 3.</p>"));
  CHECK(has("<h2>Table</h2>"));
  CHECK(has("<tr><th>quantity</th><th>value</th></tr>\n<tr><td>phi</td><td>0.82 +- 0.01</td></tr>\n"
            "<tr><td>Z</td><td>3.4</td></tr>\n</table>"));
  CHECK(has("<ul>\n<li>first</li>\n<li>second</li>\n</ul>"));
  CHECK(has("<figure><a href=\"figure6.svg\"><img src=\"figure6.png\" alt=\"figure 6\"></a></figure>"));
  CHECK(has("<pre>&lt;raw&gt; `kept`\n</pre>"));
  CHECK(!has("|---|"));
}
