// Deposition to rest with the deck's law, then the bulk solid fraction and contact number
// exactly as /work/shared/bench/lammps/analyze.py defines them (ported below).
//
// usage: dem_settle [DATA_FILE] [DUMP_OUT] [SCHEME]
//   DATA_FILE default: ../shared/bench/lammps/data/rl_N3600_s1.data (from the repo root)
//   DUMP_OUT  optional: LAMMPS-style dump (ITEM: BOX BOUNDS / ITEM: ATOMS id type radius
//             x y vx vy c_cn) readable by analyze.py, to cross-check this port
//   SCHEME    gear (default) | vv_half (velocity Verlet, half-step velocity, as LAMMPS)
//             | analyze (no steps: analyse the packing as loaded, e.g. settled_N3600.data)
// Stop: kinetic energy per mobile grain < 1e-8 * pi * 0.5833333 * g * 1.5 (in.rl's ketol),
// checked every 1000 steps, at most 3,000,000 steps. As the deck (compute erotate/sphere),
// the rotational part uses I = 2/5 m R^2 (the engine's discs have I = 1/2 m R^2; the
// engine's rotational energy is scaled by 0.8 for the criterion only).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "deck_engine.hpp"
#include "dem/engine.hpp"
#include "formats/lammps_data.hpp"
#include "stage/tool_help.hpp"

namespace {

struct Disc {
  long id;
  int type;
  double r, x, y, vx, vy;
  int cn;
};

// Area of the disc (centre yc, radius R) below the line y = t (analyze.py's below()).
double below(double yc, double R, double t) {
  const double h = std::max(-R, std::min(R, t - yc));
  return R * R * (std::numbers::pi - std::acos(h / R)) + h * std::sqrt(std::max(0.0, R * R - h * h));
}

struct Analysis {
  std::size_t n_mobile = 0;
  double W = 0, dmean = 0, yb = 0, yt = 0, lo = 0, hi = 0, phi = 0;
  double z1 = 0, zall = 0, rattlers = 0, zb1 = 0, zball = 0;
};

// analyze.py, line by line: discs with x wrapped into [xlo, xhi).
Analysis analyze(const std::vector<Disc>& rows, double xlo, double W) {
  Analysis a;
  a.W = W;
  std::vector<const Disc*> mob, bot;
  for (const Disc& r : rows) (r.type == 1 ? mob : bot).push_back(&r);
  a.n_mobile = mob.size();
  for (const Disc* r : mob) a.dmean += 2 * r->r;
  a.dmean /= double(mob.size());
  for (const Disc* r : bot) a.yb += r->y + r->r;
  a.yb /= double(bot.size());
  const int ncol = std::max(1, int(std::floor(W / (2 * a.dmean))));
  std::vector<double> colmax(ncol, 0.0);
  std::vector<char> has(ncol, 0);
  for (const Disc* r : mob) {
    const int c = std::min(ncol - 1, int((r->x - xlo) / W * ncol));
    const double t = r->y + r->r;
    if (!has[c] || t > colmax[c]) colmax[c] = t, has[c] = 1;
  }
  double s = 0;
  int n = 0;
  for (int c = 0; c < ncol; ++c)
    if (has[c]) s += colmax[c], ++n;
  a.yt = s / n;
  a.lo = a.yb + 2 * a.dmean;
  a.hi = a.yt - 2 * a.dmean;
  double area = 0;  // all discs, bottom included, as phi_slab in analyze.py
  for (const Disc& r : rows) area += below(r.y, r.r, a.hi) - below(r.y, r.r, a.lo);
  a.phi = area / (W * (a.hi - a.lo));
  double c1 = 0, call = 0, b1 = 0, ball = 0;
  std::size_t n1 = 0, nb = 0, nb1 = 0;
  for (const Disc* r : mob) {
    call += r->cn;
    if (r->cn >= 1) c1 += r->cn, ++n1;
    if (a.lo <= r->y && r->y <= a.hi) {
      ball += r->cn, ++nb;
      if (r->cn >= 1) b1 += r->cn, ++nb1;
    }
  }
  a.z1 = c1 / double(n1);
  a.zall = call / double(mob.size());
  a.rattlers = 1 - double(n1) / double(mob.size());
  a.zb1 = b1 / double(nb1);
  a.zball = ball / double(nb);
  return a;
}

}  // namespace

const char* const kUsage = R"(dem_settle: deposition to rest with the LAMMPS deck's law, then the bulk solid fraction
and contact number as ../shared/bench/lammps/analyze.py defines them.

usage: dem_settle [DATA_FILE] [DUMP_OUT] [gear|vv_half|analyze]
  DATA_FILE  default ../shared/bench/lammps/data/rl_N3600_s1.data
  DUMP_OUT   optional: a LAMMPS-style dump of the settled packing, for analyze.py
  analyze    no steps: analyse the packing as loaded (e.g. settled_N3600.data)
Prints the steps taken, phi_bulk and Z. Writes only DUMP_OUT, if given.
Example: dem_settle ../shared/bench/lammps/data/rl_N900_s1.data
)";

int main(int argc, char** argv) {
  if (gsr::stage::answered_help_or_version(argc, argv, kUsage)) return 0;
  using namespace gsr::dem;
  const std::string path = argc > 1 ? argv[1]
                                    : std::string(GSR_SOURCE_DIR) +
                                          "/../shared/bench/lammps/data/rl_N3600_s1.data";
  const std::string dump = argc > 2 ? argv[2] : "";
  const std::string scheme = argc > 3 ? argv[3] : "gear";
  try {
    const LammpsData d = read_lammps_data(path);
    const Packing p = d.packing();
    const EngineParams e = gsr::bench::deck_engine_params(p, scheme);
    if (scheme != "gear" && scheme != "vv_half" && scheme != "analyze") {
      std::fprintf(stderr, "dem_settle: SCHEME is gear, vv_half or analyze\n");
      return 2;
    }
    Engine eng(p, e);
    const double g = e.gravity;
    const double ketol = 1e-8 * std::numbers::pi * 0.5833333 * g * 1.5;
    const std::size_t mobile = d.count_type(1);
    const std::size_t max_steps = scheme == "analyze" ? 0 : 3000000, every = 1000;
    std::printf("dem_settle: %s N=%zu k_n=%.6g dt=%.6g gamma_n=%.6g ketol=%.6g scheme=%s\n",
                path.c_str(), mobile, e.contact.k_n, e.dt, e.contact.gamma_n, ketol, scheme.c_str());
    const auto ke_deck = [&] {  // deck's KE per mobile grain: rotational part with 2/5 m R^2
      return (eng.translational_kinetic_energy() + 0.8 * eng.rotational_kinetic_energy()) /
             double(mobile);
    };
    double kepg = ke_deck();
    bool settled = false;
    const auto t0 = std::chrono::steady_clock::now();
    while (eng.step_count() < max_steps) {
      eng.run(every);
      kepg = ke_deck();
      if (eng.step_count() % 20000 == 0)
        std::printf("  step=%llu kepg=%.6g\n", (unsigned long long)eng.step_count(), kepg);
      if (kepg < ketol) {
        settled = true;
        break;
      }
    }
    const auto t1 = std::chrono::steady_clock::now();
    const double wall = std::chrono::duration<double>(t1 - t0).count();
    const double ke_half = (eng.translational_kinetic_energy() + eng.rotational_kinetic_energy()) /
                           double(mobile);
    std::printf("settled=%s steps=%llu wall=%.2fs ns_per_particle_step=%.2f kepg(2/5)=%.4g "
                "kepg(1/2)=%.4g\n",
                settled ? "yes" : "NO", (unsigned long long)eng.step_count(), wall,
                eng.step_count() ? wall * 1e9 / (double(mobile) * double(eng.step_count())) : 0.0,
                kepg, ke_half);

    // Discs at rest; x wrapped into [xlo, xhi). Contacts counted geometrically (all pairs,
    // minimum image, R_i + R_j - distance >= 0), as LAMMPS compute contact/atom.
    const double W = p.width, xlo = d.xlo;
    std::vector<Disc> rows(eng.size());
    for (std::size_t i = 0; i < eng.size(); ++i) {
      double x = std::fmod(eng.x(i), W);  // engine x is relative to xlo
      if (x < 0) x += W;
      rows[i] = {d.id[i], d.type[i], eng.state().radius[i], xlo + x, eng.y(i), eng.vx(i),
                 eng.vy(i), 0};
    }
    for (std::size_t i = 0; i < rows.size(); ++i)
      for (std::size_t j = i + 1; j < rows.size(); ++j) {
        double dx = rows[j].x - rows[i].x;
        if (dx > 0.5 * W) dx -= W;
        if (dx < -0.5 * W) dx += W;
        const double dy = rows[j].y - rows[i].y, rs = rows[i].r + rows[j].r;
        if (dx * dx + dy * dy <= rs * rs) ++rows[i].cn, ++rows[j].cn;
      }
    const Analysis a = analyze(rows, xlo, W);
    std::printf("N_mobile=%zu W=%.4f <d>=%.4f yb=%.3f yt=%.3f H=%.3f aspect(H/W)=%.3f\n",
                a.n_mobile, a.W, a.dmean, a.yb, a.yt, a.yt - a.yb, (a.yt - a.yb) / a.W);
    std::printf("phi_bulk=%.4f  slab=[%.3f, %.3f]\n", a.phi, a.lo, a.hi);
    std::printf("Z(>=1 contact)=%.4f  Z(all mobile)=%.4f  rattlers(0 contacts)=%.3f  "
                "Z_bulk(>=1)=%.4f  Z_bulk(all)=%.4f\n",
                a.z1, a.zall, a.rattlers, a.zb1, a.zball);
    // LAMMPS references: N=3600 from the lammps README (218k steps, 0.818, 3.379); N=900
    // steps from the README (121k), phi and Z = this port on data/settled_N900.data.
    if (mobile == 3600 || mobile == 900)
      std::printf("compare (engine vs LAMMPS N=%zu s1): steps %llu vs %s, phi_bulk %.4f vs %s, "
                  "Z(>=1) %.4f vs %s\n",
                  mobile, (unsigned long long)eng.step_count(),
                  mobile == 3600 ? "218000" : "121000", a.phi, mobile == 3600 ? "0.818" : "0.8136",
                  a.z1, mobile == 3600 ? "3.379" : "3.3367");

    if (!dump.empty()) {
      std::FILE* f = std::fopen(dump.c_str(), "w");
      if (!f) {
        std::fprintf(stderr, "dem_settle: cannot write %s\n", dump.c_str());
        return 1;
      }
      std::fprintf(f, "ITEM: TIMESTEP\n%llu\nITEM: NUMBER OF ATOMS\n%zu\n",
                   (unsigned long long)eng.step_count(), rows.size());
      std::fprintf(f, "ITEM: BOX BOUNDS pp ff pp\n%.10g %.10g\n%.10g %.10g\n-0.5 0.5\n", d.xlo,
                   d.xhi, d.ylo, d.yhi);
      std::fprintf(f, "ITEM: ATOMS id type radius x y vx vy c_cn\n");
      std::vector<std::size_t> order(rows.size());
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::sort(order.begin(), order.end(),
                [&](std::size_t u, std::size_t v) { return rows[u].id < rows[v].id; });
      for (std::size_t k : order) {
        const Disc& r = rows[k];
        std::fprintf(f, "%ld %d %.17g %.17g %.17g %.10g %.10g %d\n", r.id, r.type, r.r, r.x,
                     r.y, r.vx, r.vy, r.cn);
      }
      std::fclose(f);
      std::printf("dump written: %s\n", dump.c_str());
    }
  } catch (const gsr::Error& err) {
    std::fprintf(stderr, "dem_settle: %s\n", err.what());
    return err.exit_code();
  }
}
