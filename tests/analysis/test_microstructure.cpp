// Checks of the microstructure measures (lib/analysis/microstructure.hpp) on packings whose
// answers are known exactly: square and hexagonal lattices, single discs, hand-made layers.
#include "analysis/microstructure.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/error.hpp"

using namespace gsr::analysis;

namespace {

constexpr double kPi = 3.141592653589793238462643383279502884;
constexpr double kDeg = kPi / 180.0;

void add_disc(PackingView& v, double x, double y, double r, bool fixed) {
  v.x.push_back(x);
  v.y.push_back(y);
  v.radius.push_back(r);
  v.fixed.push_back(fixed ? 1 : 0);
}

// Brute-force contact finder independent of the code under test: every pair (and periodic
// image, shift in {-W, 0, W}) whose centre distance is the sum of radii within 1e-9.
// Forces: fn = 1 + 0.01 * (index), ft = 0.
void find_contacts(PackingView& v) {
  v.contacts.clear();
  const std::size_t n = v.x.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (const double s : {-v.width, 0.0, v.width}) {
        const double dx = v.x[j] - v.x[i] + s, dy = v.y[j] - v.y[i];
        const double rr = v.radius[i] + v.radius[j];
        if (dx * dx + dy * dy <= rr * rr * (1.0 + 1e-9)) {
          const double fn = 1.0 + 0.01 * static_cast<double>(v.contacts.size());
          v.contacts.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j), s,
                                fn, 0.0});
        }
      }
}

// Square lattice: nc columns, a fixed row at y = 0 and M mobile rows at y = 2 R k, x = 2 R i.
PackingView square_lattice(int nc, int M, double R) {
  PackingView v;
  v.width = 2.0 * R * nc;
  for (int k = 0; k <= M; ++k)
    for (int i = 0; i < nc; ++i) add_disc(v, 2.0 * R * i, 2.0 * R * k, R, k == 0);
  find_contacts(v);
  return v;
}

// Hexagonal (triangular) lattice: rows at y = k sqrt(3) R, odd rows shifted by R.
PackingView hex_lattice(int nc, int M, double R) {
  PackingView v;
  v.width = 2.0 * R * nc;
  for (int k = 0; k <= M; ++k)
    for (int i = 0; i < nc; ++i)
      add_disc(v, 2.0 * R * i + R * (k % 2), k * std::sqrt(3.0) * R, R, k == 0);
  find_contacts(v);
  return v;
}

double integral(const std::vector<double>& p, double w) {
  double s = 0.0;
  for (const double q : p) s += q * w;
  return s;
}

// Expects a gsr::Error of kind bad_input whose message contains `what`.
template <class F>
void check_bad_input(F f, const std::string& what) {
  bool thrown = false;
  try {
    f();
  } catch (const gsr::Error& e) {
    thrown = true;
    CHECK(e.kind() == gsr::ErrorKind::bad_input);
    INFO("message: ", e.what());
    CHECK(std::string(e.what()).find(what) != std::string::npos);
  }
  CHECK_MESSAGE(thrown, "expected gsr::Error containing: ", what);
}

}  // namespace

TEST_CASE("micro lattice square: contact angles 0/90, Z = 4 in the bulk, a4 = 2") {
  const int nc = 8, M = 10;
  const double R = 0.5;
  const PackingView v = square_lattice(nc, M, R);
  const std::size_t H = static_cast<std::size_t>(M * nc);        // horizontal mobile-mobile
  const std::size_t V = static_cast<std::size_t>((M - 1) * nc);  // vertical mobile-mobile

  const ContactNumbers z = contact_numbers(v);
  CHECK(z.n_mobile == static_cast<std::size_t>(M * nc));
  CHECK(z.n_mobile_mobile == H + V);
  CHECK(z.n_bottom == static_cast<std::size_t>(nc));
  CHECK(z.n_fixed_fixed == static_cast<std::size_t>(nc));
  CHECK(z.z_all == doctest::Approx((4.0 * (M - 1) + 3.0) / M).epsilon(1e-14));
  REQUIRE(z.has_bulk);
  CHECK(z.n_bulk > 0);
  CHECK(z.z_bulk_all == 4.0);
  CHECK(z.z_bulk_nonrattler == 4.0);
  CHECK(z.n_rattlers_0 == 0u);

  // Mobile-mobile only: bins 0 (horizontal) and 18 (vertical) are the only non-empty ones.
  const AngleHistograms h = angle_histograms(v);
  REQUIRE(h.contact.size() == 36u);
  const double w = h.bin_width;
  CHECK(w == doctest::Approx(5.0 * kDeg).epsilon(1e-15));
  CHECK(h.n_contacts == H + V);
  for (std::size_t k = 0; k < 36; ++k) {
    INFO("bin ", k);
    if (k == 0)
      CHECK(h.contact[k] == doctest::Approx(double(H) / double(H + V) / w).epsilon(1e-13));
    else if (k == 18)
      CHECK(h.contact[k] == doctest::Approx(double(V) / double(H + V) / w).epsilon(1e-13));
    else
      CHECK(h.contact[k] == 0.0);
    // ft = 0: forces are along the normals
    CHECK(h.force[k] == doctest::Approx(h.contact[k]).epsilon(1e-13));
  }
  CHECK(h.centers_deg[18] == 90.0);

  // With the bottom contacts, as many vertical as horizontal contacts: a2 = 0, a4 = 2.
  const Fabric fb = fabric(v, true);
  CHECK(fb.n_contacts == 2 * H);
  CHECK(fb.fxx == doctest::Approx(0.5).epsilon(1e-14));
  CHECK(fb.fyy == doctest::Approx(0.5).epsilon(1e-14));
  CHECK(std::fabs(fb.fxy) < 1e-15);
  CHECK(std::fabs(fb.anisotropy) < 1e-14);
  CHECK(std::fabs(fb.a2) < 1e-14);
  CHECK(fb.a4 == doctest::Approx(2.0).epsilon(1e-14));
  CHECK(std::fabs(fb.theta4) < 1e-12);  // lobes at 0 and 90 degrees

  // Without them, a slight excess of horizontal contacts: a = a2 = 2 (H - V) / (H + V).
  const Fabric f = fabric(v);
  const double a_expect = 2.0 * (double(H) - double(V)) / double(H + V);
  CHECK(f.a2 == doctest::Approx(a_expect).epsilon(1e-13));
  CHECK(f.anisotropy == doctest::Approx(a_expect).epsilon(1e-13));
  CHECK(std::fabs(f.theta2) < 1e-12);
  CHECK(std::fabs(f.theta_f) < 1e-12);
  CHECK(f.a4 == doctest::Approx(2.0).epsilon(1e-14));

  // Whole periods of the lattice (2R) deep inside: phi = pi / 4.
  CHECK(solid_fraction(v, 3.0 + 0.123, 3.0 + 0.123 + 4 * 2.0 * R) ==
        doctest::Approx(kPi / 4.0).epsilon(1e-12));
  // Layer geometry: y_bottom = R, y_top = 2RM + R, h = 2RM; the bulk slab
  // [5R, 2RM - 3R] covers whole periods, so phi_bulk = pi/4 and h_equiv = h.
  const LayerGeometry g = layer_geometry(v);
  CHECK(g.d_mean == 2.0 * R);
  CHECK(g.y_bottom == R);
  CHECK(g.y_top == 2.0 * R * M + R);
  CHECK(g.h == 2.0 * R * M);
  CHECK(g.n_columns == static_cast<std::size_t>(nc / 2));
  CHECK(g.n_columns_used == static_cast<std::size_t>(nc / 2));
  REQUIRE(g.has_bulk);
  CHECK(g.bulk_lo == 5.0 * R);
  CHECK(g.bulk_hi == 2.0 * R * M - 3.0 * R);
  CHECK(g.phi_bulk == doctest::Approx(kPi / 4.0).epsilon(1e-12));
  CHECK(bulk_solid_fraction(v) == g.phi_bulk);
  CHECK(g.mobile_area == doctest::Approx(M * nc * kPi * R * R).epsilon(1e-14));
  CHECK(g.h_equiv == doctest::Approx(g.h).epsilon(1e-12));
}

TEST_CASE("micro lattice hexagonal: angles 0/60/120, a2 = a4 = 0, Z = 6, phi = pi/(2 sqrt 3)") {
  const int nc = 10, M = 30;
  const double R = 0.5;
  const PackingView v = hex_lattice(nc, M, R);
  const std::size_t n_row = static_cast<std::size_t>(M * nc);

  const ContactNumbers z = contact_numbers(v);
  REQUIRE(z.has_bulk);
  CHECK(z.z_bulk_all == 6.0);
  CHECK(z.n_bottom == 2 * static_cast<std::size_t>(nc));

  // With the bottom contacts the three directions are equally populated.
  const AngleHistograms h = angle_histograms(v, 5.0, true);
  const double w = h.bin_width;
  CHECK(h.n_contacts == 3 * n_row);
  for (std::size_t k = 0; k < h.contact.size(); ++k) {
    INFO("bin ", k);
    if (k == 0 || k == 12 || k == 24)
      CHECK(h.contact[k] == doctest::Approx(1.0 / (3.0 * w)).epsilon(1e-13));
    else
      CHECK(h.contact[k] == 0.0);
  }
  CHECK(integral(h.contact, w) == doctest::Approx(1.0).epsilon(1e-14));

  const Fabric fb = fabric(v, true);
  CHECK(std::fabs(fb.a2) < 1e-13);
  CHECK(std::fabs(fb.a4) < 1e-13);
  CHECK(std::fabs(fb.anisotropy) < 1e-13);
  CHECK(fb.fxx == doctest::Approx(0.5).epsilon(1e-13));

  // Mobile-mobile only: the bottom row's two diagonal contacts are missing.
  const AngleHistograms hm = angle_histograms(v);
  CHECK(hm.n_contacts == n_row + 2 * (n_row - static_cast<std::size_t>(nc)));
  CHECK(hm.contact[0] > hm.contact[12]);
  CHECK(hm.contact[12] == doctest::Approx(hm.contact[24]).epsilon(1e-14));

  // The area density is periodic in y with period p = sqrt(3) R, so a slab of whole periods
  // anywhere inside the lattice gives the lattice value exactly (up to rounding).
  const double p = std::sqrt(3.0) * R;
  const double phi_hex = kPi / (2.0 * std::sqrt(3.0));
  CHECK(phi_hex == doctest::Approx(0.9069).epsilon(1e-4));
  CHECK(solid_fraction(v, 5.0 * p + 0.37, 5.0 * p + 0.37 + 7.0 * p) ==
        doctest::Approx(phi_hex).epsilon(1e-12));
  // The bulk slab [y_bottom + 2<d>, y_top - 2<d>] is not a whole number of periods: its
  // error is at most p * max|rho - phi| / L <= p / L (the density rho is in [0, 1]).
  const LayerGeometry g = layer_geometry(v);
  const double L = g.bulk_hi - g.bulk_lo;
  CHECK(g.y_top == doctest::Approx(M * p + R).epsilon(1e-14));
  CHECK(std::fabs(g.phi_bulk - phi_hex) <= p / L);
}

TEST_CASE("micro slab area of a single disc: full, half, circular segment") {
  PackingView v;
  v.width = 10.0;
  add_disc(v, 3.0, 0.0, 1.0, false);
  // fully inside: pi R^2
  CHECK(solid_fraction(v, -2.0, 2.0) * 10.0 * 4.0 == doctest::Approx(kPi).epsilon(1e-15));
  // half cut by the slab boundary: pi R^2 / 2
  CHECK(solid_fraction(v, 0.0, 3.0) * 10.0 * 3.0 == doctest::Approx(kPi / 2.0).epsilon(1e-15));
  CHECK(solid_fraction(v, -5.0, 0.0) * 10.0 * 5.0 == doctest::Approx(kPi / 2.0).epsilon(1e-15));
  // below y = R/2: R^2 (pi - acos(1/2)) + (R/2) sqrt(R^2 - R^2/4) = 2 pi/3 + sqrt(3)/4
  CHECK(solid_fraction(v, -1.5, 0.5) * 10.0 * 2.0 ==
        doctest::Approx(2.0 * kPi / 3.0 + std::sqrt(3.0) / 4.0).epsilon(1e-15));
  // a thin slab through the centre: ~ 2 R * thickness
  CHECK(solid_fraction(v, -1e-4, 1e-4) * 10.0 == doctest::Approx(2.0).epsilon(1e-8));
  // outside: 0
  CHECK(solid_fraction(v, 1.0, 2.0) == 0.0);
  // straddling the periodic boundary still counts fully; radius scales as R^2
  PackingView u;
  u.width = 4.0;
  add_disc(u, 0.1, 1.0, 0.5, true);
  CHECK(solid_fraction(u, 0.0, 2.0) * 4.0 * 2.0 == doctest::Approx(kPi * 0.25).epsilon(1e-15));
}

TEST_CASE("micro histogram normalisation and force orientation") {
  // 720 pairs of mobile discs whose normals sweep [0, 360) degrees in 0.5 degree steps
  // (offset 0.125 degree: no angle on a bin edge): every 5-degree bin gets exactly 20
  // normals, so the contact density is flat at 1/pi.
  PackingView v;
  v.width = 1e6;
  const int n = 720;
  for (int k = 0; k < n; ++k) {
    const double th = (k * 0.5 + 0.125) * kDeg;
    const double x0 = 10.0 * k, y0 = 0.0;
    add_disc(v, x0, y0, 0.5, false);
    add_disc(v, x0 + std::cos(th), y0 + std::sin(th), 0.5, false);
    const double fn = 1.0 + 0.5 * std::sin(0.37 * k) * std::sin(0.37 * k);
    // ft = fn: the force is the normal rotated by +45 degrees (t = (-n_y, n_x))
    v.contacts.push_back({static_cast<std::uint32_t>(2 * k), static_cast<std::uint32_t>(2 * k + 1),
                          0.0, fn, fn});
  }
  const AngleHistograms h = angle_histograms(v);
  const double w = h.bin_width;
  CHECK(h.n_contacts == static_cast<std::size_t>(n));
  CHECK(h.n_zero_force == 0u);
  CHECK(integral(h.contact, w) == doctest::Approx(1.0).epsilon(1e-14));
  CHECK(integral(h.contact_weighted, w) == doctest::Approx(1.0).epsilon(1e-14));
  CHECK(integral(h.force, w) == doctest::Approx(1.0).epsilon(1e-14));
  CHECK(integral(h.force_weighted, w) == doctest::Approx(1.0).epsilon(1e-14));
  for (std::size_t k = 0; k < 36; ++k) {
    INFO("bin ", k);
    CHECK(h.contact[k] == doctest::Approx(1.0 / kPi).epsilon(1e-13));
    // force histogram = contact histogram shifted by 45 degrees = 9 bins (flat too)
    CHECK(h.force[k] == doctest::Approx(1.0 / kPi).epsilon(1e-13));
  }
  const Fabric f = fabric(v);
  CHECK(std::fabs(f.a2) < 1e-12);
  CHECK(std::fabs(f.a4) < 1e-12);

  // A single horizontal contact with fn = ft = 1: force (1, 1), at 45 degrees (bin 9); with
  // the opposite tangential force at 135 degrees (bin 27). The weighted versions agree.
  PackingView s;
  s.width = 100.0;
  add_disc(s, 1.0, 1.0, 0.5, false);
  add_disc(s, 2.0, 1.0, 0.5, false);
  s.contacts.push_back({0, 1, 0.0, 1.0, 1.0});
  AngleHistograms hs = angle_histograms(s);
  CHECK(hs.contact[0] == doctest::Approx(1.0 / hs.bin_width));
  CHECK(hs.force[9] == doctest::Approx(1.0 / hs.bin_width));
  CHECK(hs.force_weighted[9] == doctest::Approx(1.0 / hs.bin_width));
  s.contacts[0].ft = -1.0;
  hs = angle_histograms(s);
  CHECK(hs.force[27] == doctest::Approx(1.0 / hs.bin_width));
  // zero force: no force angle, the force histograms stay empty
  s.contacts[0].fn = 0.0;
  s.contacts[0].ft = 0.0;
  hs = angle_histograms(s);
  CHECK(hs.n_zero_force == 1u);
  CHECK(integral(hs.force, hs.bin_width) == 0.0);
  CHECK(integral(hs.contact, hs.bin_width) == doctest::Approx(1.0));
  // other bin widths: 10 degrees gives 18 bins
  CHECK(angle_histograms(v, 10.0).contact.size() == 18u);
}

TEST_CASE("micro rattler: a disc with 0 contacts changes Z_all but not Z_nonrattler") {
  PackingView v = square_lattice(6, 8, 0.5);
  const ContactNumbers z0 = contact_numbers(v);
  CHECK(z0.z_all == z0.z_nonrattler);
  CHECK(z0.z_2 == z0.z_nonrattler);
  // a floating disc far from everything (inside the layer so the top is unchanged)
  add_disc(v, 1.5, 2.5, 0.1, false);
  const ContactNumbers z1 = contact_numbers(v);
  CHECK(z1.n_mobile == z0.n_mobile + 1);
  CHECK(z1.n_rattlers_0 == 1u);
  CHECK(z1.z_nonrattler == z0.z_nonrattler);
  CHECK(z1.z_2 == z0.z_2);
  CHECK(z1.z_all == doctest::Approx(z0.z_all * z0.n_mobile / (z0.n_mobile + 1.0)));
  CHECK(z1.z_all < z0.z_all);
  CHECK(z1.rattler_fraction_0 == doctest::Approx(1.0 / z1.n_mobile));

  // Hand-made: fixed F; mobile A (3 contacts), B (1 contact), C (0 contacts).
  PackingView m;
  m.width = 50.0;
  add_disc(m, 0.0, 0.0, 0.5, true);   // 0: F
  add_disc(m, 0.0, 1.0, 0.5, false);  // 1: A on F
  add_disc(m, 1.0, 1.0, 0.5, false);  // 2: B right of A
  add_disc(m, 20.0, 1.0, 0.5, false);  // 3: C alone
  add_disc(m, -1.0, 1.0, 0.5, false);  // 4: D left of A
  m.contacts = {{0, 1, 0.0, 1.0, 0.0}, {1, 2, 0.0, 1.0, 0.0}, {1, 4, 0.0, 1.0, 0.0}};
  const ContactNumbers zm = contact_numbers(m);
  CHECK(zm.per_disc == std::vector<std::uint32_t>{1, 3, 1, 0, 1});
  CHECK(zm.n_mobile == 4u);
  CHECK(zm.z_all == 5.0 / 4.0);
  CHECK(zm.z_nonrattler == 5.0 / 3.0);
  CHECK(zm.z_2 == 3.0);
  CHECK(zm.n_rattlers_0 == 1u);
  CHECK(zm.n_rattlers_1 == 3u);
  CHECK(zm.rattler_fraction_1 == 0.75);
  CHECK(zm.n_bottom == 1u);
  CHECK(zm.n_mobile_mobile == 2u);
  CHECK_FALSE(zm.has_bulk);  // one layer: no bulk slab
}

TEST_CASE("micro periodic wrap: a contact across the boundary gets the right angle") {
  // A at x = 0.2, B at x = W - 0.666..., B's image at x - W touches A at 150 degrees.
  PackingView v;
  v.width = 10.0;
  const double c30 = std::sqrt(3.0) / 2.0;
  add_disc(v, 0.2, 1.0, 0.5, false);
  add_disc(v, 0.2 - c30 + 10.0, 1.5, 0.5, false);
  v.contacts.push_back({0, 1, -10.0, 1.0, 0.0});
  const AngleHistograms h = angle_histograms(v);
  CHECK(h.contact[30] == doctest::Approx(1.0 / h.bin_width));
  const Fabric f = fabric(v);
  CHECK(f.theta2 == doctest::Approx(150.0 * kDeg).epsilon(1e-14));
  CHECK(f.theta_f == doctest::Approx(150.0 * kDeg).epsilon(1e-14));
  CHECK(f.a2 == doctest::Approx(2.0).epsilon(1e-14));
  // the same pair listed the other way round (i = B, j = A, shift = +W): same orientation
  v.contacts[0] = {1, 0, 10.0, 1.0, 0.0};
  CHECK(angle_histograms(v).contact[30] == doctest::Approx(1.0 / h.bin_width));

  // Column assignment wraps x into [0, W): a disc at x = -0.1 is in the last column.
  PackingView g;
  g.width = 8.0;  // <d> = 1 -> 4 columns of width 2
  for (int i = 0; i < 8; ++i) add_disc(g, i + 0.5, 0.0, 0.5, true);
  add_disc(g, -0.1, 3.0, 0.5, false);  // wraps to 7.9: column 3
  add_disc(g, 8.3, 1.0, 0.5, false);   // wraps to 0.3: column 0
  add_disc(g, 2.5, 2.0, 0.5, false);   // column 1
  add_disc(g, 3.9, 1.2, 0.5, false);   // column 1, lower
  const LayerGeometry lg = layer_geometry(g);
  CHECK(lg.n_columns == 4u);
  CHECK(lg.n_columns_used == 3u);  // column 2 is empty and skipped
  CHECK(lg.y_bottom == 0.5);
  CHECK(lg.y_top == doctest::Approx((3.5 + 1.5 + 2.5) / 3.0).epsilon(1e-15));
  CHECK(lg.h == doctest::Approx((3.5 + 1.5 + 2.5) / 3.0 - 0.5).epsilon(1e-15));
  CHECK_FALSE(lg.has_bulk);
  CHECK(std::isnan(lg.phi_bulk));
}

TEST_CASE("micro layer geometry: column count uses Python's float floor division") {
  // W = 1, <d> = 0.05: Python's 1.0 // 0.1 is 9.0 (floor(1.0 / 0.1) would be 10).
  PackingView v;
  v.width = 1.0;
  add_disc(v, 0.5, 0.0, 0.025, true);
  add_disc(v, 0.5, 0.05, 0.025, false);
  const LayerGeometry g = layer_geometry(v);
  CHECK(g.d_mean == 0.05);
  CHECK(g.n_columns == 9u);
  // W smaller than 2<d>: one column
  v.width = 0.08;
  add_disc(v, 0.01, 0.0, 0.025, true);
  v.x[1] = 0.04;
  v.x[0] = 0.07;
  CHECK(layer_geometry(v).n_columns == 1u);
}

TEST_CASE("micro bad input throws gsr::Error with a clear message") {
  const PackingView good = square_lattice(4, 3, 0.5);
  REQUIRE_NOTHROW(validate(good));
  {
    PackingView v = good;
    v.radius.pop_back();
    check_bad_input([&] { contact_numbers(v); }, "different lengths");
  }
  {
    PackingView v = good;
    v.fixed.push_back(0);
    check_bad_input([&] { fabric(v); }, "different lengths");
  }
  {
    PackingView v = good;
    v.contacts[2].j = static_cast<std::uint32_t>(v.x.size());
    check_bad_input([&] { angle_histograms(v); }, "contact index out of range");
  }
  {
    PackingView v = good;
    v.contacts[0].j = v.contacts[0].i;
    check_bad_input([&] { fabric(v); }, "itself");
  }
  for (const double w : {0.0, -1.0, std::nan("")}) {
    PackingView v = good;
    v.width = w;
    check_bad_input([&] { layer_geometry(v); }, "width");
  }
  {
    PackingView v = good;
    v.radius[3] = 0.0;
    check_bad_input([&] { solid_fraction(v, 0.0, 1.0); }, "radius");
  }
  check_bad_input([&] { solid_fraction(good, 1.0, 1.0); }, "hi > lo");
  check_bad_input([&] { angle_histograms(good, 7.0); }, "divide 180");
  check_bad_input([&] { angle_histograms(good, 0.0); }, "bin width");
  check_bad_input([&] { bulk_solid_fraction(good); }, "too thin");
  {
    PackingView v = good;
    for (auto& f : v.fixed) f = 0;
    check_bad_input([&] { layer_geometry(v); }, "fixed (bottom) disc");
    CHECK_NOTHROW(contact_numbers(v));  // contact numbers do not need a bottom line
  }
  {
    PackingView v = good;
    v.y[1] = v.y[0];
    v.x[1] = v.x[0];
    v.contacts = {{0, 1, 0.0, 1.0, 0.0}};
    check_bad_input([&] { fabric(v); }, "coincident");
  }
}

TEST_CASE("bands of a square lattice: phi pi/4 and Z 4 inside, the fabric of two axes, the top band's missing neighbours") {
  // 8 columns, 32 mobile rows of radius 1/2: 4 bands of 8 rows each from the top of the
  // bottom line (y = 1/2) to the mean top (y = 32.5).
  const PackingView v = square_lattice(8, 32, 0.5);
  const auto bands = band_microstructure(v, 4);
  REQUIRE(bands.size() == 4);
  for (std::size_t b = 0; b < bands.size(); ++b) {
    CHECK(bands[b].hi - bands[b].lo == doctest::Approx(8.0));
    CHECK(bands[b].grains == 64);  // 8 rows of 8 centres
    // The square lattice's solid fraction pi/4, exactly for slabs of whole periods.
    CHECK(bands[b].phi == doctest::Approx(kPi / 4.0).epsilon(1e-9));
    // Only the angles 0 and 90 degrees: a2 from the unequal numbers of the two, a4 = 2.
    CHECK(bands[b].a4 == doctest::Approx(2.0).epsilon(1e-9));
  }
  CHECK(bands[1].z == doctest::Approx(4.0));
  CHECK(bands[2].z == doctest::Approx(4.0));
  CHECK(bands[3].z == doctest::Approx((7.0 * 4.0 + 3.0) / 8.0));  // the top row has no disc above
  CHECK(bands[0].z == doctest::Approx(4.0));                     // the bottom row touches the fixed line
  check_bad_input([&] { band_microstructure(v, 0); }, "no band");
}
