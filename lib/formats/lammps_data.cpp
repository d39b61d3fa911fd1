#include "formats/lammps_data.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <numeric>
#include <sstream>

#include "core/error.hpp"

namespace gsr::dem {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream s(line);
  std::string w;
  while (s >> w) out.push_back(w);
  return out;
}

std::string strip_comment(const std::string& line) {
  const auto p = line.find('#');
  return p == std::string::npos ? line : line.substr(0, p);
}

struct Parser {
  const std::string& path;
  std::size_t line_no = 0;

  [[noreturn]] void fail(const std::string& what, const std::string& value,
                         const std::string& expected) const {
    throw Error::input(what, {path, "line " + std::to_string(line_no), value, expected});
  }
  double number(const std::string& w) const {
    double v = 0.0;
    const auto r = std::from_chars(w.data(), w.data() + w.size(), v);
    if (r.ec != std::errc() || r.ptr != w.data() + w.size() || !std::isfinite(v))
      fail("not a number", w, "a finite floating-point number");
    return v;
  }
  long integer(const std::string& w) const {
    long v = 0;
    const auto r = std::from_chars(w.data(), w.data() + w.size(), v);
    if (r.ec != std::errc() || r.ptr != w.data() + w.size()) fail("not an integer", w, "an integer");
    return v;
  }
};

}  // namespace

std::size_t LammpsData::count_type(int t) const {
  return std::size_t(std::count(type.begin(), type.end(), t));
}

Packing LammpsData::packing() const {
  Packing p;
  p.width = xhi - xlo;
  for (std::size_t k = 0; k < id.size(); ++k)
    p.add(0.5 * diameter[k], x[k] - xlo, y[k], type[k] == 2, vx[k], vy[k], wz[k]);
  return p;
}

LammpsData read_lammps_data(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error::input("cannot open LAMMPS data file", {path, "", "", "a readable file"});
  LammpsData d;
  d.path = path;
  Parser ps{path};
  std::string line;
  long atoms = -1;
  bool have_x = false, have_y = false, have_atoms = false;
  std::vector<long> ix;
  std::vector<long> vel_id;
  std::vector<double> vel_vx, vel_vy, vel_wz;
  std::string section;  // "" = header

  std::getline(in, line);  // first line is a title
  ++ps.line_no;
  while (std::getline(in, line)) {
    ++ps.line_no;
    const std::string raw = line;
    const auto w = split(strip_comment(line));
    if (w.empty()) continue;
    // Section keywords start with a letter.
    if (std::isalpha(static_cast<unsigned char>(w[0][0]))) {
      section = w[0];
      if (section == "Atoms") {
        const auto c = raw.find('#');
        if (c != std::string::npos && split(raw.substr(c + 1)) != std::vector<std::string>{"sphere"})
          ps.fail("unsupported atom style", raw.substr(c + 1), "sphere");
        have_atoms = true;
      } else if (section != "Velocities") {
        ps.fail("unsupported section", section, "Atoms or Velocities");
      }
      continue;
    }
    if (section.empty()) {
      if (w.size() == 2 && w[1] == "atoms") {
        atoms = ps.integer(w[0]);
      } else if (w.size() == 3 && w[1] == "atom" && w[2] == "types") {
        // any count; types other than 1 and 2 are refused per atom below
      } else if (w.size() == 4 && w[2] == "xlo" && w[3] == "xhi") {
        d.xlo = ps.number(w[0]);
        d.xhi = ps.number(w[1]);
        have_x = true;
      } else if (w.size() == 4 && w[2] == "ylo" && w[3] == "yhi") {
        d.ylo = ps.number(w[0]);
        d.yhi = ps.number(w[1]);
        have_y = true;
      } else if (w.size() == 4 && w[2] == "zlo" && w[3] == "zhi") {
        // 2D: ignored
      } else {
        ps.fail("unsupported header line", raw, "N atoms, N atom types or a box line");
      }
    } else if (section == "Atoms") {
      if (w.size() != 7 && w.size() != 10)
        ps.fail("wrong number of columns in Atoms", std::to_string(w.size()),
                "7 (id type diameter density x y z) or 10 (with image flags)");
      d.id.push_back(ps.integer(w[0]));
      const long t = ps.integer(w[1]);
      if (t != 1 && t != 2) ps.fail("unsupported atom type", w[1], "1 (mobile) or 2 (fixed)");
      d.type.push_back(int(t));
      const double dia = ps.number(w[2]);
      if (!(dia > 0.0)) ps.fail("non-positive diameter", w[2], "> 0");
      d.diameter.push_back(dia);
      d.density.push_back(ps.number(w[3]));
      d.x.push_back(ps.number(w[4]));
      d.y.push_back(ps.number(w[5]));
      ix.push_back(w.size() == 10 ? ps.integer(w[7]) : 0);
    } else {  // Velocities
      if (w.size() != 7)
        ps.fail("wrong number of columns in Velocities", std::to_string(w.size()),
                "7 (id vx vy vz wx wy wz)");
      vel_id.push_back(ps.integer(w[0]));
      vel_vx.push_back(ps.number(w[1]));
      vel_vy.push_back(ps.number(w[2]));
      vel_wz.push_back(ps.number(w[6]));
    }
  }
  ps.line_no = 0;
  auto fail_file = [&](const std::string& what, const std::string& value,
                       const std::string& expected) {
    throw Error::input(what, {path, "", value, expected});
  };
  if (!have_x || !have_y) fail_file("box lines missing", "", "xlo xhi and ylo yhi");
  if (!have_atoms) fail_file("Atoms section missing", "", "Atoms # sphere");
  if (atoms >= 0 && std::size_t(atoms) != d.id.size())
    fail_file("atom count differs from the header", std::to_string(d.id.size()),
              std::to_string(atoms));

  // Sort by id; ids must be unique. Velocities are matched by id (absent: zero).
  const std::size_t n = d.id.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return d.id[a] < d.id[b]; });
  LammpsData s;
  s.path = d.path;
  s.xlo = d.xlo;
  s.xhi = d.xhi;
  s.ylo = d.ylo;
  s.yhi = d.yhi;
  const double lx = d.xhi - d.xlo;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t o = order[k];
    if (k > 0 && d.id[o] == s.id.back())
      fail_file("duplicate atom id", std::to_string(d.id[o]), "unique ids");
    s.id.push_back(d.id[o]);
    s.type.push_back(d.type[o]);
    s.diameter.push_back(d.diameter[o]);
    s.density.push_back(d.density[o]);
    s.x.push_back(d.x[o] + double(ix[o]) * lx);
    s.y.push_back(d.y[o]);
  }
  s.vx.assign(n, 0.0);
  s.vy.assign(n, 0.0);
  s.wz.assign(n, 0.0);
  for (std::size_t k = 0; k < vel_id.size(); ++k) {
    const auto it = std::lower_bound(s.id.begin(), s.id.end(), vel_id[k]);
    if (it == s.id.end() || *it != vel_id[k])
      fail_file("velocity for an unknown atom id", std::to_string(vel_id[k]), "an id of Atoms");
    const std::size_t i = std::size_t(it - s.id.begin());
    s.vx[i] = vel_vx[k];
    s.vy[i] = vel_vy[k];
    s.wz[i] = vel_wz[k];
  }
  return s;
}

DeckParams lammps_deck_params(const Packing& p, double gravity, double kappa, double kt_ratio,
                              double mu, double r_min, double steps_per_tc) {
  DeckParams d;
  double mass = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.fixed[i]) mass += pi * p.radius[i] * p.radius[i];
  d.pressure = mass * gravity / p.width;
  d.k_n = kappa * d.pressure;
  d.k_t = kt_ratio * d.k_n;
  d.m_eff_min = pi * r_min * r_min / 2.0;
  d.gamma_n = 2.0 * std::sqrt(d.k_n / d.m_eff_min);
  d.t_c = pi * std::sqrt(d.m_eff_min / d.k_n);
  d.dt = d.t_c / steps_per_tc;
  d.contact = ContactCoefficients::lammps_hooke_history(d.k_n, d.k_t, mu, d.m_eff_min);
  return d;
}

}  // namespace gsr::dem
