// Microstructure measures of a static packing; definitions in microstructure.hpp.
#include "analysis/microstructure.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "core/det_math.hpp"
#include "core/error.hpp"

namespace gsr::analysis {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string num(double v) {
  std::string s = std::to_string(v);
  return s;
}

[[noreturn]] void bad(const std::string& message, const std::string& key = {},
                      const std::string& value = {}, const std::string& expected = {}) {
  throw gsr::Error::input("microstructure: " + message, gsr::ErrorContext{{}, key, value, expected});
}

// Python's float floor division a // b for a >= 0, b > 0 (CPython float_floor_div).
double py_floordiv(double a, double b) {
  const double mod = std::fmod(a, b);
  const double div = (a - mod) / b;
  double floordiv = std::floor(div);
  if (div - floordiv > 0.5) floordiv += 1.0;
  return floordiv;
}

// acos(u) for u in [-1, 1] through det::atan2.
double det_acos(double u) { return gsr::det::atan2(std::sqrt((1.0 - u) * (1.0 + u)), u); }

// Area of the disc (centre yc, radius R) below the line y = t.
double area_below(double yc, double R, double t) {
  double h = t - yc;
  if (h < -R) h = -R;
  if (h > R) h = R;
  const double u = h / R;
  const double s = R * R - h * h;
  return R * R * (gsr::det::pi - det_acos(u)) + h * std::sqrt(s > 0.0 ? s : 0.0);
}

// Fold an angle in [-pi, pi] into [0, pi).
double fold_pi(double t) {
  if (t < 0.0) t += gsr::det::pi;
  if (t >= gsr::det::pi) t -= gsr::det::pi;
  if (t < 0.0) t = 0.0;
  return t;
}

struct Normal {
  double nx, ny;
};

Normal contact_normal(const PackingView& v, const PackingView::Contact& c) {
  const double dx = v.x[c.j] - v.x[c.i] + c.shift;
  const double dy = v.y[c.j] - v.y[c.i];
  const double d = std::sqrt(dx * dx + dy * dy);
  return {dx / d, dy / d};
}

bool selected(const PackingView& v, const PackingView::Contact& c, bool include_bottom) {
  const bool fi = v.fixed[c.i] != 0, fj = v.fixed[c.j] != 0;
  if (fi && fj) return false;
  if (fi || fj) return include_bottom;
  return true;
}

std::size_t count_mobile(const PackingView& v) {
  std::size_t n = 0;
  for (std::size_t k = 0; k < v.fixed.size(); ++k) n += v.fixed[k] == 0 ? 1 : 0;
  return n;
}

}  // namespace

void validate(const PackingView& v) {
  if (!(v.width > 0.0) || !std::isfinite(v.width))
    bad("periodic width must be positive and finite", "width", num(v.width), "W > 0");
  const std::size_t n = v.x.size();
  if (v.y.size() != n || v.radius.size() != n || v.fixed.size() != n)
    bad("per-disc arrays have different lengths", "x/y/radius/fixed",
        std::to_string(n) + "/" + std::to_string(v.y.size()) + "/" +
            std::to_string(v.radius.size()) + "/" + std::to_string(v.fixed.size()),
        "equal lengths");
  if (n > std::numeric_limits<std::uint32_t>::max()) bad("too many discs", "x", std::to_string(n));
  for (std::size_t k = 0; k < n; ++k) {
    if (!std::isfinite(v.x[k]) || !std::isfinite(v.y[k]))
      bad("disc position is not finite", "disc " + std::to_string(k));
    if (!(v.radius[k] > 0.0) || !std::isfinite(v.radius[k]))
      bad("disc radius must be positive and finite", "radius[" + std::to_string(k) + "]",
          num(v.radius[k]), "R > 0");
  }
  for (std::size_t c = 0; c < v.contacts.size(); ++c) {
    const auto& ct = v.contacts[c];
    const std::string key = "contacts[" + std::to_string(c) + "]";
    if (ct.i >= n || ct.j >= n)
      bad("contact index out of range", key,
          "i=" + std::to_string(ct.i) + " j=" + std::to_string(ct.j),
          "indices < " + std::to_string(n));
    if (ct.i == ct.j) bad("contact of a disc with itself", key, "i=j=" + std::to_string(ct.i));
    if (!std::isfinite(ct.shift) || !std::isfinite(ct.fn) || !std::isfinite(ct.ft))
      bad("contact shift or force is not finite", key);
    const double dx = v.x[ct.j] - v.x[ct.i] + ct.shift;
    const double dy = v.y[ct.j] - v.y[ct.i];
    if (!(dx * dx + dy * dy > 0.0))
      bad("contact between coincident centres (no normal direction)", key);
  }
}

LayerGeometry layer_geometry(const PackingView& v) {
  validate(v);
  const std::size_t n = v.x.size();
  LayerGeometry g{};
  std::size_t n_mob = 0, n_fix = 0;
  double sum_d = 0.0, sum_top_fixed = 0.0, area = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    if (v.fixed[k] != 0) {
      sum_top_fixed += v.y[k] + v.radius[k];
      ++n_fix;
    } else {
      sum_d += 2.0 * v.radius[k];
      area += gsr::det::pi * v.radius[k] * v.radius[k];
      ++n_mob;
    }
  }
  if (n_mob == 0) bad("layer geometry needs at least one mobile disc", "fixed");
  if (n_fix == 0) bad("layer geometry needs at least one fixed (bottom) disc", "fixed");
  g.d_mean = sum_d / static_cast<double>(n_mob);
  g.y_bottom = sum_top_fixed / static_cast<double>(n_fix);
  g.mobile_area = area;

  const double W = v.width;
  double ncol_d = py_floordiv(W, 2.0 * g.d_mean);
  if (ncol_d < 1.0) ncol_d = 1.0;
  if (ncol_d > 1e7) bad("too many columns (width / mean diameter too large)", "width", num(W));
  const std::size_t ncol = static_cast<std::size_t>(ncol_d);
  g.n_columns = ncol;
  std::vector<double> colmax(ncol, 0.0);
  std::vector<std::uint8_t> used(ncol, 0);
  for (std::size_t k = 0; k < n; ++k) {
    if (v.fixed[k] != 0) continue;
    double xw = v.x[k] - W * std::floor(v.x[k] / W);
    if (xw >= W || xw < 0.0) xw = 0.0;
    double cd = std::floor(xw / W * static_cast<double>(ncol));
    if (cd > static_cast<double>(ncol - 1)) cd = static_cast<double>(ncol - 1);
    if (cd < 0.0) cd = 0.0;
    const std::size_t c = static_cast<std::size_t>(cd);
    const double t = v.y[k] + v.radius[k];
    if (used[c] == 0 || t > colmax[c]) colmax[c] = t;
    used[c] = 1;
  }
  double sum_top = 0.0;
  std::size_t n_used = 0;
  for (std::size_t c = 0; c < ncol; ++c) {
    if (used[c] == 0) continue;
    sum_top += colmax[c];
    ++n_used;
  }
  g.n_columns_used = n_used;
  g.y_top = sum_top / static_cast<double>(n_used);
  g.h = g.y_top - g.y_bottom;
  g.bulk_lo = g.y_bottom + 2.0 * g.d_mean;
  g.bulk_hi = g.y_top - 2.0 * g.d_mean;
  g.has_bulk = g.bulk_hi > g.bulk_lo;
  if (g.has_bulk) {
    g.phi_bulk = solid_fraction(v, g.bulk_lo, g.bulk_hi);
    g.h_equiv = g.mobile_area / (W * g.phi_bulk);
  } else {
    g.phi_bulk = kNaN;
    g.h_equiv = kNaN;
  }
  return g;
}

double solid_fraction(const PackingView& v, double lo, double hi) {
  validate(v);
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo))
    bad("slab bounds must be finite with hi > lo", "slab", "[" + num(lo) + ", " + num(hi) + "]",
        "lo < hi");
  double a = 0.0;
  for (std::size_t k = 0; k < v.x.size(); ++k)
    a += area_below(v.y[k], v.radius[k], hi) - area_below(v.y[k], v.radius[k], lo);
  return a / (v.width * (hi - lo));
}

double bulk_solid_fraction(const PackingView& v) {
  const LayerGeometry g = layer_geometry(v);
  if (!g.has_bulk)
    bad("layer too thin for a bulk slab [y_bottom + 2<d>, y_top - 2<d>]", "bulk",
        "h=" + num(g.h) + " <d>=" + num(g.d_mean), "h > 4 <d>");
  return g.phi_bulk;
}

ContactNumbers contact_numbers(const PackingView& v) {
  validate(v);
  const std::size_t n = v.x.size();
  ContactNumbers z{};
  z.per_disc.assign(n, 0);
  z.n_contacts = v.contacts.size();
  for (const auto& c : v.contacts) {
    ++z.per_disc[c.i];
    ++z.per_disc[c.j];
    const bool fi = v.fixed[c.i] != 0, fj = v.fixed[c.j] != 0;
    if (fi && fj)
      ++z.n_fixed_fixed;
    else if (fi || fj)
      ++z.n_bottom;
    else
      ++z.n_mobile_mobile;
  }
  z.n_mobile = count_mobile(v);
  if (z.n_mobile == 0) bad("contact numbers need at least one mobile disc", "fixed");
  double s_all = 0.0, s_1 = 0.0, s_2 = 0.0;
  std::size_t n_1 = 0, n_2 = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (v.fixed[k] != 0) continue;
    const double zk = static_cast<double>(z.per_disc[k]);
    s_all += zk;
    if (z.per_disc[k] >= 1) {
      s_1 += zk;
      ++n_1;
    }
    if (z.per_disc[k] >= 2) {
      s_2 += zk;
      ++n_2;
    }
  }
  const double nm = static_cast<double>(z.n_mobile);
  z.n_rattlers_0 = z.n_mobile - n_1;
  z.n_rattlers_1 = z.n_mobile - n_2;
  z.z_all = s_all / nm;
  z.z_nonrattler = n_1 > 0 ? s_1 / static_cast<double>(n_1) : kNaN;
  z.z_2 = n_2 > 0 ? s_2 / static_cast<double>(n_2) : kNaN;
  z.rattler_fraction_0 = static_cast<double>(z.n_rattlers_0) / nm;
  z.rattler_fraction_1 = static_cast<double>(z.n_rattlers_1) / nm;

  z.has_bulk = false;
  z.n_bulk = 0;
  z.z_bulk_all = kNaN;
  z.z_bulk_nonrattler = kNaN;
  if (z.n_mobile < n) {  // there are fixed discs: the layer geometry is defined
    const LayerGeometry g = layer_geometry(v);
    if (g.has_bulk) {
      double sb = 0.0, sb1 = 0.0;
      std::size_t nb = 0, nb1 = 0;
      for (std::size_t k = 0; k < n; ++k) {
        if (v.fixed[k] != 0 || !(g.bulk_lo <= v.y[k] && v.y[k] <= g.bulk_hi)) continue;
        const double zk = static_cast<double>(z.per_disc[k]);
        sb += zk;
        ++nb;
        if (z.per_disc[k] >= 1) {
          sb1 += zk;
          ++nb1;
        }
      }
      if (nb > 0) {
        z.has_bulk = true;
        z.n_bulk = nb;
        z.z_bulk_all = sb / static_cast<double>(nb);
        z.z_bulk_nonrattler = nb1 > 0 ? sb1 / static_cast<double>(nb1) : kNaN;
      }
    }
  }
  return z;
}

AngleHistograms angle_histograms(const PackingView& v, double bin_deg, bool include_bottom) {
  validate(v);
  if (!(bin_deg > 0.0) || !(bin_deg <= 180.0))
    bad("bin width must be in (0, 180] degrees", "bin_deg", num(bin_deg));
  const double nb_d = std::floor(180.0 / bin_deg + 0.5);
  if (std::fabs(nb_d * bin_deg - 180.0) > 1e-9 * 180.0 || nb_d > 1e6)
    bad("bin width must divide 180 degrees", "bin_deg", num(bin_deg), "180 / bin_deg integer");
  const std::size_t nb = static_cast<std::size_t>(nb_d);
  AngleHistograms h{};
  h.bin_width = gsr::det::pi / nb_d;
  h.centers_deg.resize(nb);
  for (std::size_t k = 0; k < nb; ++k) h.centers_deg[k] = static_cast<double>(k) * (180.0 / nb_d);
  h.contact.assign(nb, 0.0);
  h.contact_weighted.assign(nb, 0.0);
  h.force.assign(nb, 0.0);
  h.force_weighted.assign(nb, 0.0);

  auto bin_of = [&](double theta) {  // theta in [0, pi)
    double b = std::floor(theta / h.bin_width + 0.5);
    if (b >= nb_d) b -= nb_d;
    if (b < 0.0) b = 0.0;
    if (b > nb_d - 1.0) b = nb_d - 1.0;
    return static_cast<std::size_t>(b);
  };

  double wc = 0.0, nf = 0.0, wf = 0.0;
  for (const auto& c : v.contacts) {
    if (!selected(v, c, include_bottom)) continue;
    const Normal nrm = contact_normal(v, c);
    const double fx = c.fn * nrm.nx - c.ft * nrm.ny;
    const double fy = c.fn * nrm.ny + c.ft * nrm.nx;
    const double fmag = std::sqrt(c.fn * c.fn + c.ft * c.ft);
    const std::size_t bc = bin_of(fold_pi(gsr::det::atan2(nrm.ny, nrm.nx)));
    ++h.n_contacts;
    h.contact[bc] += 1.0;
    h.contact_weighted[bc] += fmag;
    wc += fmag;
    if (fmag > 0.0) {
      const std::size_t bf = bin_of(fold_pi(gsr::det::atan2(fy, fx)));
      h.force[bf] += 1.0;
      h.force_weighted[bf] += fmag;
      nf += 1.0;
      wf += fmag;
    } else {
      ++h.n_zero_force;
    }
  }
  auto normalise = [&](std::vector<double>& p, double total) {
    if (!(total > 0.0)) return;
    const double s = total * h.bin_width;
    for (std::size_t k = 0; k < p.size(); ++k) p[k] /= s;
  };
  normalise(h.contact, static_cast<double>(h.n_contacts));
  normalise(h.contact_weighted, wc);
  normalise(h.force, nf);
  normalise(h.force_weighted, wf);
  return h;
}

Fabric fabric(const PackingView& v, bool include_bottom) {
  validate(v);
  Fabric f{};
  double sxx = 0.0, sxy = 0.0, syy = 0.0, sc2 = 0.0, ss2 = 0.0, sc4 = 0.0, ss4 = 0.0;
  std::size_t m = 0;
  for (const auto& c : v.contacts) {
    if (!selected(v, c, include_bottom)) continue;
    const Normal nrm = contact_normal(v, c);
    const double c2 = nrm.nx * nrm.nx - nrm.ny * nrm.ny;  // cos 2 theta
    const double s2 = 2.0 * nrm.nx * nrm.ny;               // sin 2 theta
    sxx += nrm.nx * nrm.nx;
    sxy += nrm.nx * nrm.ny;
    syy += nrm.ny * nrm.ny;
    sc2 += c2;
    ss2 += s2;
    sc4 += c2 * c2 - s2 * s2;
    ss4 += 2.0 * c2 * s2;
    ++m;
  }
  f.n_contacts = m;
  if (m == 0) {
    f.fxx = f.fxy = f.fyy = f.lambda_max = f.lambda_min = f.anisotropy = f.theta_f = kNaN;
    f.cos2 = f.sin2 = f.cos4 = f.sin4 = f.a2 = f.theta2 = f.a4 = f.theta4 = kNaN;
    return f;
  }
  const double inv = 1.0 / static_cast<double>(m);
  f.fxx = sxx * inv;
  f.fxy = sxy * inv;
  f.fyy = syy * inv;
  const double half_diff = 0.5 * (f.fxx - f.fyy);
  const double r = std::sqrt(half_diff * half_diff + f.fxy * f.fxy);
  const double mid = 0.5 * (f.fxx + f.fyy);
  f.lambda_max = mid + r;
  f.lambda_min = mid - r;
  f.anisotropy = 2.0 * (f.lambda_max - f.lambda_min) / (f.lambda_max + f.lambda_min);
  f.theta_f = fold_pi(0.5 * gsr::det::atan2(2.0 * f.fxy, f.fxx - f.fyy));
  f.cos2 = sc2 * inv;
  f.sin2 = ss2 * inv;
  f.cos4 = sc4 * inv;
  f.sin4 = ss4 * inv;
  f.a2 = 2.0 * std::sqrt(f.cos2 * f.cos2 + f.sin2 * f.sin2);
  f.theta2 = fold_pi(0.5 * gsr::det::atan2(f.sin2, f.cos2));
  f.a4 = 2.0 * std::sqrt(f.cos4 * f.cos4 + f.sin4 * f.sin4);
  double t4 = 0.25 * gsr::det::atan2(f.sin4, f.cos4);  // in [-pi/4, pi/4]
  if (t4 < 0.0) t4 += 0.5 * gsr::det::pi;
  if (t4 >= 0.5 * gsr::det::pi) t4 -= 0.5 * gsr::det::pi;
  if (t4 < 0.0) t4 = 0.0;
  f.theta4 = t4;
  return f;
}

}  // namespace gsr::analysis

namespace gsr::analysis {

std::vector<BandMicrostructure> band_microstructure(const PackingView& view, int bands) {
  if (bands < 1) throw Error::input("no band", {.key = "--bands", .value = std::to_string(bands), .expected = ">= 1"});
  const LayerGeometry g = layer_geometry(view);
  const ContactNumbers z = contact_numbers(view);
  const double height = (g.y_top - g.y_bottom) / bands;
  const auto band_of = [&](double y) {
    const double b = std::floor((y - g.y_bottom) / height);
    return b >= 0 && b < bands ? static_cast<int>(b) : -1;
  };
  std::vector<BandMicrostructure> out(static_cast<std::size_t>(bands));
  std::vector<double> z_sum(out.size(), 0.0);
  for (int b = 0; b < bands; ++b) {
    out[b].lo = g.y_bottom + b * height;
    out[b].hi = g.y_bottom + (b + 1) * height;
    out[b].phi = solid_fraction(view, out[b].lo, out[b].hi);
  }
  for (std::size_t i = 0; i < view.radius.size(); ++i) {
    const int b = view.fixed[i] ? -1 : band_of(view.y[i]);
    if (b < 0) continue;
    ++out[b].grains;
    z_sum[b] += z.per_disc[i];
  }
  // Each band's contacts (by midpoint), sorted into them once; the fabric of one band at a
  // time on a copy of the view that holds only them.
  std::vector<std::vector<PackingView::Contact>> contacts(out.size());
  for (const PackingView::Contact& c : view.contacts) {
    const int b = band_of(0.5 * (view.y[c.i] + view.y[c.j]));
    if (b >= 0) contacts[b].push_back(c);
  }
  PackingView in_band = view;
  for (int b = 0; b < bands; ++b) {
    out[b].z = out[b].grains ? z_sum[b] / double(out[b].grains) : std::nan("");
    in_band.contacts = std::move(contacts[b]);
    const Fabric f = fabric(in_band);
    out[b].contacts = f.n_contacts;
    out[b].a2 = f.a2;
    out[b].a4 = f.a4;
    out[b].theta4 = f.theta4;
  }
  return out;
}

}  // namespace gsr::analysis
