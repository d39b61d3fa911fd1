#include "equilibrium/microstructure_output.hpp"

#include <cstdio>

namespace gsr::equilibrium {

analysis::PackingView packing_view(const dem::Engine& engine) {
  const dem::ParticleState& s = engine.state();
  analysis::PackingView v;
  v.width = engine.width();
  v.x = s.x[0];
  v.y = s.y[0];
  v.radius = s.radius;
  v.fixed = s.fixed;
  for (const auto& c : engine.contact_forces()) v.contacts.push_back({c.i, c.j, c.shift, c.f_n, c.f_t});
  return v;
}

std::string write_microstructure(artifact::ArtifactWriter& out, const dem::Engine& engine) {
  const analysis::PackingView view = packing_view(engine);
  const analysis::LayerGeometry geo = analysis::layer_geometry(view);
  const analysis::ContactNumbers z = analysis::contact_numbers(view);
  const std::string m = "microstructure/";
  const auto scalar = [&](const std::string& name, double value, const char* units, const char* what) {
    out.write<double>(m + name, std::vector<double>{value}, units, what);
  };
  scalar("d_mean", geo.d_mean, "length", "mean diameter of the mobile grains <d>");
  scalar("y_bottom", geo.y_bottom, "length", "mean top of the bottom line (fixed discs: y + R)");
  scalar("y_top", geo.y_top, "length", "mean over columns 2<d> wide of the highest grain top");
  scalar("h", geo.h, "length", "layer thickness y_top - y_bottom (the h of the elastic fit)");
  scalar("h_equiv", geo.h_equiv, "length", "grain area / (W phi_bulk): thickness at the bulk solid fraction");
  scalar("bulk_lo", geo.bulk_lo, "length", "bulk slab bottom: y_bottom + 2<d>");
  scalar("bulk_hi", geo.bulk_hi, "length", "bulk slab top: y_top - 2<d>");
  scalar("phi_bulk", geo.phi_bulk, "1", "solid fraction of the bulk slab (exact disc areas)");
  scalar("z_all", z.z_all, "1", "mean contacts per mobile grain, bottom contacts included");
  scalar("z_nonrattler", z.z_nonrattler, "1", "mean contacts per mobile grain with >= 1 contact");
  scalar("z_bulk_all", z.z_bulk_all, "1", "mean contacts per mobile grain in the bulk slab");
  out.write<std::uint64_t>(m + "contact_counts",
                           std::vector<std::uint64_t>{z.n_contacts, z.n_mobile_mobile, z.n_bottom, z.n_rattlers_0,
                                                      z.n_rattlers_1},
                           "1", "contacts: all, mobile-mobile, with the bottom; grains with 0, with < 2 contacts");

  const analysis::AngleHistograms hist = analysis::angle_histograms(view, 5.0, false);
  out.write<double>(m + "angle_bin_centers", hist.centers_deg, "degree",
                    "bin centres (5-degree bins, angles from the horizontal folded into [0, 180))");
  out.write<double>(m + "contact_angle_density", hist.contact, "1/radian",
                    "probability density of contact-normal angles (mobile-mobile contacts)");
  out.write<double>(m + "force_angle_density", hist.force, "1/radian",
                    "probability density of contact-force orientations (mobile-mobile contacts)");
  out.write<double>(m + "force_angle_density_weighted", hist.force_weighted, "1/radian",
                    "force-orientation density weighted by the force magnitude");

  const analysis::Fabric f = analysis::fabric(view, false);
  out.write<double>(m + "fabric", std::vector<double>{f.fxx, f.fxy, f.fyy, f.anisotropy, f.a2, f.theta2, f.a4, f.theta4},
                    "", "fabric <n_x n_x>, <n_x n_y>, <n_y n_y>, anisotropy, a2, theta2 [rad], a4, theta4 [rad]");

  char text[160];
  std::snprintf(text, sizeof text, "phi_bulk %.4f, Z %.3f (non-rattlers %.3f), h %.2f, a2 %.3f, a4 %.3f",
                geo.phi_bulk, z.z_all, z.z_nonrattler, geo.h, f.a2, f.a4);
  return text;
}

}  // namespace gsr::equilibrium
