// Microstructure of a static 2D disc packing (Atman et al. 2005, "Simulation model and
// parameters" and figure 6): layer geometry, solid fraction, contact numbers, contact and
// force angle distributions, fabric.
//
// Geometry: N discs, periodic in x with period `width` (W), gravity along -y. Discs flagged
// `fixed` form the bottom line; the others are mobile. Contact normals point from disc i to
// disc j: n = d / |d| with d = (x_j - x_i + shift, y_j - y_i); the tangent is
// t = (-n_y, n_x); the contact force (on j, by i) is fn n + ft t.
//
// Angles are measured from the horizontal (+x) axis and folded into [0, pi): a direction and
// its opposite are the same orientation.
//
// Reproducibility: only det::atan2 (SLEEF) is used for transcendental functions, sqrt, floor
// and fmod (exact in IEEE 754) come from <cmath>; every sum is a plain loop over disc or
// contact index in increasing order. Results are bit-identical across CPUs.
//
// Bad input (mismatched array lengths, W <= 0 or non-finite, radius <= 0, contact index out
// of range or i == j, coincident contact centres, non-finite values, empty slab, ...) throws
// gsr::Error (ErrorKind::bad_input).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace gsr::analysis {

struct PackingView {
  double width = 0;  // periodic width W > 0
  std::vector<double> x, y, radius;  // per disc
  std::vector<std::uint8_t> fixed;   // per disc, nonzero = fixed (bottom line)
  struct Contact {
    std::uint32_t i, j;  // disc indices, i != j (i < j by convention, not required)
    double shift;        // x-shift of j's image: separation = (x_j - x_i + shift, y_j - y_i)
    double fn, ft;       // normal force (>= 0 repulsive), tangential force along t = (-n_y, n_x)
  };
  std::vector<Contact> contacts;  // touching pairs
};

// Throws gsr::Error (bad input) unless the view is consistent (see the file comment).
void validate(const PackingView& view);

// ---------------------------------------------------------------------------------------
// 1. Layer geometry. Definitions identical to /work/shared/bench/lammps/analyze.py:
//   d_mean   = <d> = (sum over mobile discs of 2 R) / N_mobile.
//   y_bottom = (sum over fixed discs of (y + R)) / N_fixed: the mean top of the bottom line.
//   columns  : ncol = max(1, floor(W / (2 <d>))) (floor as Python's float `//`), a disc is
//              in column min(ncol - 1, floor(xw / W * ncol)), xw = x wrapped into [0, W).
//   y_top    = mean over the non-empty columns (in column order) of the highest mobile disc
//              top (y + R) in the column.
//   h        = y_top - y_bottom: THE thickness used for the elastic fits (the fitted Poisson
//              ratio depends on it; it is the free surface's mean height, measured from the
//              top of the bottom line, not from the centres).
//   bulk     = slab [y_bottom + 2 <d>, y_top - 2 <d>] (the bulk starts 2 mean diameters above
//              the bottom line and ends 2 mean diameters below the mean top);
//   phi_bulk = solid_fraction(view, bulk_lo, bulk_hi) (has_bulk = bulk_hi > bulk_lo;
//              otherwise phi_bulk and h_equiv are NaN).
//   mobile_area = sum over mobile discs of pi R^2.
//   h_equiv  = mobile_area / (W * phi_bulk): the thickness of a layer of the bulk solid
//              fraction holding the same grain area ("h_mass"). Report both h and h_equiv.
// Requires at least one mobile and one fixed disc.
struct LayerGeometry {
  double d_mean;
  double y_bottom;
  double y_top;
  double h;
  std::size_t n_columns;       // ncol
  std::size_t n_columns_used;  // non-empty columns entering y_top
  bool has_bulk;
  double bulk_lo, bulk_hi;
  double phi_bulk;
  double mobile_area;
  double h_equiv;
};
LayerGeometry layer_geometry(const PackingView& view);

// ---------------------------------------------------------------------------------------
// 2. Solid fraction of the slab lo <= y <= hi (hi > lo): the exact area of all discs (mobile
//    and fixed) inside the slab, by circular segments, divided by W (hi - lo). Per disc:
//    area below the line y = t is R^2 (pi - acos(u)) + h sqrt(R^2 - h^2), h = clamp(t - y,
//    -R, R), u = h / R, acos(u) = atan2(sqrt((1 - u)(1 + u)), u); the disc's slab area is
//    below(hi) - below(lo). (Discs straddling x = 0 or x = W count fully: periodicity.)
double solid_fraction(const PackingView& view, double lo, double hi);
// solid_fraction on the bulk slab [y_bottom + 2 <d>, y_top - 2 <d>] of layer_geometry; throws
// if the layer is too thin for a bulk slab (y_top - y_bottom <= 4 <d>).
double bulk_solid_fraction(const PackingView& view);

// ---------------------------------------------------------------------------------------
// 3. Contact numbers. z_i = number of listed contacts of disc i (contacts with fixed discs
//    included; each contact counts once for each of its two discs).
//   z_all        = mean z_i over all mobile discs.
//   z_nonrattler = mean over mobile discs with z_i >= 1 (analyze.py's "Z(>=1 contact)";
//                  LAMMPS gave 3.379 for the N=3600 RL packing).
//   z_2          = mean over mobile discs with z_i >= 2 (rattlers = discs with < 2 contacts,
//                  which cannot be in frictional equilibrium under gravity).
//   rattler_fraction_0 = fraction of mobile discs with 0 contacts; rattler_fraction_1 = with
//                  < 2 contacts. NaN means where the set is empty.
//   Bulk versions (analyze.py's Z_bulk): over mobile discs with bulk_lo <= y <= bulk_hi of
//   layer_geometry; has_bulk false (values NaN) without fixed discs or without a bulk slab.
// The paper's Z (3.39 RL, 3.517 GG) is most likely the plain mean over all grains, bottom
// contacts included, i.e. z_all; its equilibrium criterion (4) ("all particles have formed
// at least two contacts") makes z_all = z_nonrattler = z_2 for its packings. Compare with
// LAMMPS through z_nonrattler.
struct ContactNumbers {
  std::vector<std::uint32_t> per_disc;  // z_i for every disc (fixed ones too), by index
  std::size_t n_mobile;
  std::size_t n_contacts;       // all listed contacts
  std::size_t n_mobile_mobile;  // contacts between two mobile discs
  std::size_t n_bottom;         // contacts between a mobile and a fixed disc
  std::size_t n_fixed_fixed;    // contacts between two fixed discs (not counted in any mean)
  std::size_t n_rattlers_0;     // mobile discs with 0 contacts
  std::size_t n_rattlers_1;     // mobile discs with < 2 contacts
  double z_all;
  double z_nonrattler;
  double z_2;
  double rattler_fraction_0;
  double rattler_fraction_1;
  bool has_bulk;
  std::size_t n_bulk;  // mobile discs in the bulk slab
  double z_bulk_all;
  double z_bulk_nonrattler;
};
ContactNumbers contact_numbers(const PackingView& view);

// ---------------------------------------------------------------------------------------
// 4. Angle histograms (figure 6). Contacts used: between two MOBILE discs; with
//    include_bottom also mobile-fixed contacts; fixed-fixed contacts never.
//    contact angle theta = atan2(n_y, n_x) folded into [0, pi).
//    force angle   = atan2(f_y, f_x) of f = fn n + ft t, folded into [0, pi); contacts with
//                    f = 0 have no force angle and are left out of the force histograms
//                    (counted in n_zero_force).
//    Bins: nbins = 180 / bin_deg (must be an integer >= 1), width w = pi / nbins radians,
//    CENTRED on multiples of bin_deg: bin k holds angles in [(k - 1/2) w, (k + 1/2) w) modulo
//    pi, so bin 0 collects angles near 0 and near 180 degrees (horizontal), and lattice
//    directions (0, 60, 90, 120 degrees for bin_deg = 5) fall in the middle of a bin.
//    Each histogram is a probability density over [0, pi): sum_k p_k w = 1, so an isotropic
//    distribution is flat at 1/pi (all zeros if it has no contact). Weighted versions
//    weight each contact by |f| = sqrt(fn^2 + ft^2).
struct AngleHistograms {
  double bin_width;                  // radians
  std::vector<double> centers_deg;   // k * bin_deg
  std::size_t n_contacts;            // contacts in the contact histograms
  std::size_t n_zero_force;          // of them, with f = 0 (not in the force histograms)
  std::vector<double> contact;           // unweighted contact-normal angle density
  std::vector<double> contact_weighted;  // contact-normal angle, weighted by |f|
  std::vector<double> force;             // unweighted force-orientation density
  std::vector<double> force_weighted;    // force orientation, weighted by |f|
};
AngleHistograms angle_histograms(const PackingView& view, double bin_deg = 5.0,
                                 bool include_bottom = false);

// ---------------------------------------------------------------------------------------
// 5. Fabric, over the same contacts as angle_histograms (mobile-mobile, plus mobile-fixed
//    with include_bottom); all averages are plain means over contacts.
//    F_ab = <n_a n_b> (trace 1); eigenvalues lambda_max >= lambda_min;
//    anisotropy a = 2 (lambda_max - lambda_min) / (lambda_max + lambda_min)
//                 = 2 (lambda_max - lambda_min)      (Radjai's definition);
//    theta_F = direction of the major eigenvector, in [0, pi).
//    Fourier: P(theta) ~ (1/pi) (1 + a2 cos 2(theta - theta2) + a4 cos 4(theta - theta4)),
//      a2 = 2 sqrt(<cos 2t>^2 + <sin 2t>^2), theta2 = atan2(<sin 2t>, <cos 2t>) / 2 in [0, pi),
//      a4 = 2 sqrt(<cos 4t>^2 + <sin 4t>^2), theta4 = atan2(<sin 4t>, <cos 4t>) / 4 in
//      [0, pi/2) (theta4 is defined modulo 90 degrees: lobes at theta4 and theta4 + 90).
//    With this normalisation a = a2 and theta_F = theta2 exactly; isotropy gives a2 = a4 = 0,
//    a square lattice (angles 0 and 90 only) a4 = 2 (the maximum), theta4 = 0; lobes at
//    45/135 degrees give theta4 = 45 degrees. a4 is the "four-lobe anisotropy" scalar.
//    Angles theta_F, theta2, theta4 in radians. With no contact, all values are NaN.
struct Fabric {
  std::size_t n_contacts;
  double fxx, fxy, fyy;
  double lambda_max, lambda_min;
  double anisotropy;
  double theta_f;
  double cos2, sin2, cos4, sin4;  // the moments <cos 2t>, <sin 2t>, <cos 4t>, <sin 4t>
  double a2, theta2;
  double a4, theta4;
};
Fabric fabric(const PackingView& view, bool include_bottom = false);

}  // namespace gsr::analysis

namespace gsr::analysis {

// ---------------------------------------------------------------------------------------
// 6. The layer in height bands: N equal bands from y_bottom to y_top of layer_geometry; per
//    band the solid fraction of its slab (solid_fraction), the mean contact number z_i of
//    the mobile discs whose centre lies in it (bottom contacts included, as z_all), and the
//    fabric (a2, a4, theta4) of the contacts between mobile discs whose midpoint lies in it.
struct BandMicrostructure {
  double lo = 0, hi = 0;  // the band
  double phi = 0, z = 0;
  std::size_t grains = 0, contacts = 0;
  double a2 = 0, a4 = 0, theta4 = 0;
};
std::vector<BandMicrostructure> band_microstructure(const PackingView& view, int bands);

}  // namespace gsr::analysis
