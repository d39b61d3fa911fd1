#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "report/angle_table.hpp"
#include "report/packing_table.hpp"
#include "report/report_html.hpp"

TEST_CASE("report: mean and calibrated standard error over samples") {
  const auto m = gsr::report::mean_error({1.0, 2.0, 3.0, 4.0});
  CHECK(m.mean == 2.5);
  // sample standard deviation sqrt(5/3), divided by sqrt(4), times Student's sqrt(3 / 1)
  CHECK(m.error == doctest::Approx(std::sqrt(5.0 / 3.0) / 2.0 * std::sqrt(3.0)).epsilon(1e-15));
  CHECK(std::isnan(gsr::report::mean_error({7.0, 8.0, 9.0}).error));  // below 4 samples: no calibrated error
  CHECK(std::isnan(gsr::report::mean_error({7.0}).error));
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

TEST_CASE("angle table: the peaks of a profile, measured and of a theory curve") {
  const std::vector<double> x = {-1.0, -0.5, 0.0, 0.5, 1.0};
  const std::vector<double> zz = {0.1, 0.4, 0.9, 0.3, 0.0}, zz_se = {0.01, 0.02, 0.03, 0.04, 0.05};
  const std::vector<double> xz = {-0.1, -0.3, 0.0, 0.2, 0.1}, xz_se = {0.1, 0.2, 0.3, 0.4, 0.5};
  // Two samples: their sigma_zz maxima at x = 0 and 0.5, sigma_xz maxima at 0.5 and 1, minima at -0.5 and -1.
  const std::vector<double> szz = {0, 1, 5, 2, 0, /**/ 0, 1, 2, 5, 0};
  const std::vector<double> sxz = {-1, -3, 0, 2, 1, /**/ -3, -1, 0, 1, 2};
  const auto m = gsr::report::measured_peaks(x, zz, zz_se, xz, xz_se, szz, sxz);
  CHECK(m.zz_max.value == 0.9);
  CHECK(m.zz_max.value_se == 0.03);
  CHECK(m.zz_max.x == 0.25);
  CHECK(m.zz_max.x_se == doctest::Approx(0.25));  // sd sqrt(0.125) / sqrt(2)
  CHECK(m.xz_max.value == 0.2);
  CHECK(m.xz_max.value_se == 0.4);
  CHECK(m.xz_max.x == 0.75);
  CHECK(m.xz_min.value == -0.3);
  CHECK(m.xz_min.x == -0.75);
  const auto t = gsr::report::curve_peaks(x, zz, xz);
  CHECK(t.zz_max.x == 0.0);
  CHECK(t.xz_max.x == 0.5);
  CHECK(t.xz_min.x == -0.5);
  CHECK(std::isnan(t.zz_max.value_se));
  // No sample with a linear overload: no position.
  CHECK(std::isnan(gsr::report::measured_peaks(x, zz, zz_se, xz, xz_se, {}, {}).zz_max.x));
  CHECK_THROWS(gsr::report::measured_peaks(x, zz, zz_se, xz, xz_se, {1, 2, 3}, sxz));
}

TEST_CASE("angle table: superposition of +theta and -theta") {
  // A linear response: R(theta) = cos R_v + sin R_h; the residual vanishes to round-off.
  const std::vector<double> vx = {0.1, -0.4, 0.2}, vy = {1.0, 2.0, 0.5}, hx = {0.7, 0.1, -0.3}, hy = {0.2, -0.6, 0.4};
  const double c = 0.8, s = 0.6;
  const auto combine = [](const std::vector<double>& a, double ca, const std::vector<double>& b, double cb) {
    std::vector<double> r;
    for (std::size_t k = 0; k < a.size(); ++k) r.push_back(ca * a[k] + cb * b[k]);
    return r;
  };
  const auto px = combine(vx, c, hx, s), py = combine(vy, c, hy, s), mx = combine(vx, c, hx, -s),
             my = combine(vy, c, hy, -s);
  CHECK(gsr::report::superposition_residual(px, py, mx, my, vx, vy, c) < 1e-15);
  // One bottom grain off by 0.1 in one component: 0.1 / max |R(0)| = 0.1 / 2.
  auto bent = py;
  bent[1] += 0.1;
  CHECK(gsr::report::superposition_residual(px, bent, mx, my, vx, vy, c) == doctest::Approx(0.05));
  CHECK_THROWS(gsr::report::superposition_residual(px, py, mx, {1.0}, vx, vy, c));
}
