#include "report/export_csv.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/params.hpp"
#include "formats/profile_artifact.hpp"

namespace gsr::report {
namespace {

std::string number(double v) { return params::format_number(v); }

}  // namespace

std::string grains_csv(const dem::Engine& e) {
  std::string out = "id,x,y,radius,theta,vx,vy,omega,fixed\n";
  const auto& s = e.state();
  for (std::size_t i = 0; i < e.size(); ++i) {
    out += std::to_string(i) + "," + number(e.box().wrap(e.x(i))) + "," + number(e.y(i)) + "," + number(s.radius[i]) +
           "," + number(e.theta(i)) + "," + number(e.vx(i)) + "," + number(e.vy(i)) + "," + number(e.omega(i)) + "," +
           (s.fixed[i] ? "1" : "0") + "\n";
  }
  return out;
}

std::string contacts_csv(const dem::Engine& e) {
  std::string out = "i,j,x_i,y_i,x_j,y_j,normal_x,normal_y,f_n,f_t\n";
  for (const auto& c : e.contact_forces()) {
    const double xi = e.box().wrap(e.x(c.i)), yi = e.y(c.i);
    const double dx = e.x(c.j) - e.x(c.i) + c.shift, dy = e.y(c.j) - e.y(c.i);
    const dem::PairGeometry<double> g = dem::pair_geometry(dx, dy, e.state().radius[c.i], e.state().radius[c.j]);
    out += std::to_string(c.i) + "," + std::to_string(c.j) + "," + number(xi) + "," + number(yi) + "," +
           number(xi + dx) + "," + number(yi + dy) + "," + number(g.nx) + "," + number(g.ny) + "," +
           number(c.f_n) + "," + number(c.f_t) + "\n";
  }
  return out;
}

std::string profile_csv(const artifact::ArtifactReader& p) {
  const auto scaled = analysis::read_scaled_profile(p);
  const auto &x = scaled.x_over_h, &zz = scaled.h_sigma_zz, &ezz = scaled.h_se_zz, &xz = scaled.h_sigma_xz,
             &exz = scaled.h_se_xz;
  std::string out = "x_over_h,h_sigma_zz,h_se_zz,h_sigma_xz,h_se_xz\n";
  for (std::size_t k = 0; k < x.size(); ++k)
    out += number(x[k]) + "," + number(zz[k]) + "," + number(ezz[k]) + "," + number(xz[k]) + "," + number(exz[k]) + "\n";
  return out;
}

}  // namespace gsr::report
