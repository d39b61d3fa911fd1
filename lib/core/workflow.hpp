// The workflow file (workflows/<name>.yaml) as typed structs, and the parameter set of
// each stage. Units: lengths in units of the smallest radius's length scale as given
// (r_min), masses from density * pi R^2 (2D discs), time from sqrt(r_min / g) implicitly;
// see docs/parameters.md for every key. Defaults are the paper's values (DESIGN section 1).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/params.hpp"

namespace gsr {

inline const std::vector<std::string> kPreparations = {"rain-like", "grain-by-grain"};

struct GrainsParams {
  std::int64_t count = 3600;
  double r_min = 0.5;
  double r_max_over_r_min = 2.0;  // radii uniform in [r_min, r_max_over_r_min * r_min]
  double density = 1.0;           // mass per area: m = density * pi R^2
  double gravity = 1.0;
  template <class V>
  void visit(V& v) {
    v("count", count, params::between(1, 10'000'000));
    v("r_min", r_min, params::positive());
    v("r_max_over_r_min", r_max_over_r_min, params::between(1.0, 10.0));
    v("density", density, params::positive());
    v("gravity", gravity, params::positive());
  }
};

struct BoxParams {
  // Width / thickness of the final layer (the paper: 4). The periodic width is chosen
  // before deposition from the expected solid fraction (docs/parameters.md).
  double layer_aspect_ratio = 4.0;
  double expected_solid_fraction = 0.82;
  template <class V>
  void visit(V& v) {
    v("layer_aspect_ratio", layer_aspect_ratio, params::between(0.05, 100.0));
    v("expected_solid_fraction", expected_solid_fraction, params::open_between(0.0, 1.0));
  }
};

struct ContactParams {
  double kappa = 1000.0;      // k_n / P, P = total weight / width
  double kt_over_kn = 0.5;    // the paper: 0.5 (0.7 as an option)
  double mu = 0.5;            // static = dynamic Coulomb coefficient
  std::string damping = "critical-per-pair";  // or "lammps-single" (cross-check only)
  double damping_ratio = 1.0;                 // 1 = critical
  // The tangential spring's update (dem::TangentialSpring): "" (the key absent) is
  // "rectangle", so that the default's parameter files are those without the key.
  std::string tangential_spring;
  // The elastic normal law by name (dem::NormalLaws, lib/dem/contact_law_parts.hpp): ""
  // (the key absent) is "linear", likewise. prep::normal_law_of checks the name; the
  // plan calls it, so an unknown law stops the plan.
  std::string normal_law;
  // The tangential spring's stiffness law by name (dem::TangentialLaws): "" (the key
  // absent) is "linear", the constant k_t; prep::tangential_law_of checks the name.
  std::string tangential_law;
  template <class V>
  void visit(V& v) {
    v("kappa", kappa, params::positive());
    v("kt_over_kn", kt_over_kn, params::between(0.0, 10.0));
    v("mu", mu, params::at_least(0.0));
    v("damping", damping, params::Choices{{"critical-per-pair", "lammps-single"}});
    // At most 10: an explicit step is stable for dt omega (zeta + sqrt(zeta^2 + 1)) < 2,
    // zeta < 16 for one contact at t_c/50; a grain's several contacts stiffen it.
    v("damping_ratio", damping_ratio, params::between(0.0, 10.0));
    v("tangential_spring", tangential_spring, params::Choices{{"rectangle", "trapezoid"}});
    v("normal_law", normal_law, params::safe_name());
    v("tangential_law", tangential_law, params::safe_name());
  }
};

struct IntegratorParams {
  std::string scheme = "gear4";  // Allen & Tildesley 4-value Gear, or "velocity-verlet"
  std::int64_t steps_per_contact_time = 50;  // dt = t_c / this, t_c of the smallest pair
  double verlet_skin_over_r_min = 0.4;
  template <class V>
  void visit(V& v) {
    v("scheme", scheme, params::Choices{{"gear4", "velocity-verlet"}});
    v("steps_per_contact_time", steps_per_contact_time, params::between(1, 1'000'000));
    v("verlet_skin_over_r_min", verlet_skin_over_r_min, params::positive());
  }
};

struct RainLikeParams {
  double grid_spacing_over_d_max = 1.25;  // grid pitch / largest diameter (>= 1: no overlaps)
  double initial_speed = 0.1;            // random velocity components in [-v, v], units sqrt(g r_min)
  template <class V>
  void visit(V& v) {
    v("grid_spacing_over_d_max", grid_spacing_over_d_max, params::at_least(1.0));
    v("initial_speed", initial_speed, params::at_least(0.0));
  }
};

// The active region of a held grain-by-grain deposition: a grain at rest is held as well
// when it lies farther than the half-width (horizontally) from where the next grain is
// placed, and a held grain above the hold depth is set free when a grain is placed within
// the half-width of it; so the engine integrates the landing site, not the whole surface.
struct ActiveRegionParams {
  double half_width_over_d_max = 8.0;
  template <class V>
  void visit(V& v) {
    v("half_width_over_d_max", half_width_over_d_max, params::between(1.0, 1e6));
  }
};

// Grains held at rest during a grain-by-grain deposition (prep/held_pile.hpp): a grain
// whose top lies more than depth_over_d_max largest diameters below the local free surface
// and that moves slower than rest_speed is integrated no more; held grains within
// boundary_over_d_max diameters of a moving grain stay in the simulation as fixed discs,
// the others leave it until the deposition ends and every grain is released.
struct HoldParams {
  double depth_over_d_max = 4.0;
  double rest_speed = 1e-3;          // in units of sqrt(g d_max)
  double boundary_over_d_max = 1.0;
  // A held grain is set free again when the force on it (torque / R counted as a force)
  // has changed by more than this fraction of its weight since it was held; 0 keeps every
  // held grain held until the deposition ends.
  double release_force_change = 0.0;
  std::optional<ActiveRegionParams> active_region;  // absent: held by depth only
  template <class V>
  void visit(V& v) {
    v("depth_over_d_max", depth_over_d_max, params::between(1.0, 1e6));
    v("rest_speed", rest_speed, params::positive());
    v("boundary_over_d_max", boundary_over_d_max, params::between(0.5, 1e6));
    v("release_force_change", release_force_change, params::between(0.0, 1e6));
    v.section("active_region", active_region);
  }
};

// The time integration of a grain-by-grain deposition when it is not the workflow's: the
// deposition runs with this scheme and step, and its final state is re-expressed for the
// workflow's integrator (dem/retime.hpp), which relaxes it (equilibrate) and overloads it.
struct DepositionIntegratorParams {
  std::string scheme = "velocity-verlet";
  std::int64_t steps_per_contact_time = 16;
  std::int64_t steps_between_grains = 32;  // replaces grain_by_grain.steps_between_grains
  template <class V>
  void visit(V& v) {
    v("scheme", scheme, params::Choices{{"gear4", "velocity-verlet"}});
    v("steps_per_contact_time", steps_per_contact_time, params::between(1, 1'000'000));
    v("steps_between_grains", steps_between_grains, params::between(1, 1'000'000'000));
  }
};

struct GrainByGrainParams {
  std::int64_t steps_between_grains = 100;
  // A grain that has not settled onto the pile after this many steps stops the run.
  std::int64_t max_steps_per_grain = 1'000'000;
  std::optional<HoldParams> hold;  // absent: every grain integrated at every step
  std::optional<DepositionIntegratorParams> integrator;  // absent: the workflow's integrator
  // Where each grain goes (prep/placement.hpp): "" (the key absent) is "drop".
  std::string placement;
  template <class V>
  void visit(V& v) {
    v("steps_between_grains", steps_between_grains, params::between(1, 1'000'000'000));
    v("max_steps_per_grain", max_steps_per_grain, params::between(1, 1e12));
    v("placement", placement, params::Choices{{"drop", "surface-contact"}});
    v.section("hold", hold);
    v.section("integrator", integrator);
  }
};

// A relaxation ended by a static solve (response/static_finish.hpp): once a check finds
// no contact made or broken in its period, every grain with min_contacts_per_grain
// contacts and the kinetic energy below kinetic_energy_over_threshold times the test's
// threshold, the contact network is brought to static equilibrium by Newton iterations and
// put at rest; the dynamics then goes on until the five tests hold. A solve that fails
// (Newton diverges, the network is singular) is dropped; the next attempt comes no sooner
// than retry_after_steps later. No workflow uses it: its packings slide more under a load
// than the dynamics' (docs/fast-model.md, "Ending the relaxations by a static solve").
struct StaticFinishParams {
  double kinetic_energy_over_threshold = 1e3;
  std::int64_t retry_after_steps = 10'000;
  template <class V>
  void visit(V& v) {
    v("kinetic_energy_over_threshold", kinetic_energy_over_threshold, params::between(1.0, 1e12));
    v("retry_after_steps", retry_after_steps, params::between(1, 1e12));
  }
};

struct EquilibriumParams {
  std::int64_t check_every_steps = 100;
  double weight_tolerance = 1e-4;           // |F_bottom - W| / W
  double kinetic_energy_per_grain = 1e-8;   // in units of <m> g <d>
  std::int64_t min_contacts_per_grain = 2;
  std::int64_t max_steps = 20'000'000;
  std::optional<StaticFinishParams> static_finish;  // absent: dynamics alone (equilibrate only)
  template <class V>
  void visit(V& v) {
    v("check_every_steps", check_every_steps, params::between(1, 1e9));
    v("weight_tolerance", weight_tolerance, params::positive());
    v("kinetic_energy_per_grain", kinetic_energy_per_grain, params::positive());
    v("min_contacts_per_grain", min_contacts_per_grain, params::between(0, 6));
    v("max_steps", max_steps, params::between(1, 1e12));
    v.section("static_finish", static_finish);
  }
};

// With a static method: some load points of every response also run by the dynamic
// method, as the audit of the static one (its difference and the dynamic path's contact
// changes and sliding are stored beside the static results; the static ones are used).
struct DynamicAuditParams {
  std::int64_t load_points = 1;  // per response, spread evenly over its load points
  // The load directions whose responses are audited; empty (the key absent): every one.
  // A workflow-level choice: the plan leaves the audit out of the other directions' files.
  std::vector<double> directions_deg;
  template <class V>
  void visit(V& v) {
    v("load_points", load_points, params::between(1, 100'000));
    v("directions_deg", directions_deg, params::open_between(-90.0, 90.0));
  }
};

struct OverloadParams {
  double force_over_mean_weight = 0.5;  // F0 in mean grain weights (docs/response.md: why 0.5)
  std::int64_t ramp_steps = 10'000;
  std::int64_t load_points_per_sample = 8;
  std::string method = "dynamic";       // or "static" / "static-sliding" (linear-response solve)
  double linearity_tolerance = 0.02;    // response(F0) vs 2 response(F0/2), relative
  // The load point whose contact-force changes are kept (figure 7) and which gets the
  // linearity check; 0 .. load_points_per_sample - 1.
  std::int64_t figure7_load_point = 0;
  std::optional<DynamicAuditParams> dynamic_audit;  // static methods only; absent: no audit runs
  template <class V>
  void visit(V& v) {
    v("force_over_mean_weight", force_over_mean_weight, params::positive());
    v("ramp_steps", ramp_steps, params::between(1, 1e9));
    v("load_points_per_sample", load_points_per_sample, params::between(1, 100'000));
    v("method", method, params::Choices{{"dynamic", "static", "static-sliding"}});
    v("linearity_tolerance", linearity_tolerance, params::positive());
    v("figure7_load_point", figure7_load_point, params::between(0, 100'000));
    v.section("dynamic_audit", dynamic_audit);
  }
};

struct CoarseGrainParams {
  double window_over_mean_diameter = 7.5;  // l / <d>
  double x_over_h_max = 3.0;               // profiles on x/h in [-max, max]
  double x_over_h_step = 0.05;
  template <class V>
  void visit(V& v) {
    v("window_over_mean_diameter", window_over_mean_diameter, params::positive());
    v("x_over_h_max", x_over_h_max, params::open_between(0.0, 100.0));
    v("x_over_h_step", x_over_h_step, params::between(1e-4, 10.0));  // at most 2e6 profile points
  }
};

struct ElasticFitParams {
  double nu_min = 0.0;
  double nu_max = 0.49;
  std::int64_t bootstrap_resamples = 200;
  template <class V>
  void visit(V& v) {
    v("nu_min", nu_min, params::between(-1.0, 0.5));
    v("nu_max", nu_max, params::between(-1.0, 0.5));
    v("bootstrap_resamples", bootstrap_resamples, params::between(0, 1'000'000));
  }
};

// The whole workflow file.
struct Workflow {
  std::string name = "paper";
  std::string file;  // the file it was read from, as given (not a key)
  std::int64_t seed = 2005;  // master seed: every stream derives from it (core/rng.hpp)
  std::int64_t samples = 8;
  std::vector<std::string> preparations = kPreparations;
  std::vector<double> load_directions_deg = {0.0, 45.0};  // from the vertical
  // The load-angle sweep of `make angles`, from the same packings (with the load directions).
  std::vector<double> sweep_directions_deg = {-75.0, -60.0, -45.0, -30.0, -15.0, 0.0, 15.0, 30.0, 45.0, 60.0, 75.0};
  GrainsParams grains;
  BoxParams box;
  ContactParams contact;
  IntegratorParams integrator;
  RainLikeParams rain_like;
  GrainByGrainParams grain_by_grain;
  EquilibriumParams equilibrium;
  OverloadParams overload;
  CoarseGrainParams coarse_grain;
  ElasticFitParams elastic_fit;

  template <class V>
  void visit(V& v) {
    v("name", name, params::safe_name());
    v("seed", seed, params::between(0, 0x1p62));
    v("samples", samples, params::between(1, 10'000));
    v("preparations", preparations, params::Choices{kPreparations});
    v("load_directions_deg", load_directions_deg, params::open_between(-90.0, 90.0));
    v("sweep_directions_deg", sweep_directions_deg, params::open_between(-90.0, 90.0));
    v.section("grains", grains);
    v.section("box", box);
    v.section("contact", contact);
    v.section("integrator", integrator);
    v.section("rain_like", rain_like);
    v.section("grain_by_grain", grain_by_grain);
    v.section("equilibrium", equilibrium);
    v.section("overload", overload);
    v.section("coarse_grain", coarse_grain);
    v.section("elastic_fit", elastic_fit);
  }
};

// Loads and validates a workflow file, including the checks across keys. Each override
// "section.key=value" (plan --set) replaces or adds that key of the file before it is read,
// the value read as YAML (0.4, gear4, [0, 45]), so it goes through the same checks; an error
// about an overridden key names the override ("--set contact.mu=-1: contact.mu: ...").
Workflow load_workflow(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});

// The checks across the overload keys (a bad-input gsr::Error naming `file` and the key).
void check_overload(const OverloadParams& overload, const std::string& file);

// ---- The parameter set of each stage: exactly what the stage reads, so that a change
// ---- elsewhere in the workflow does not rerun it. The plan writes each as canonical
// ---- text to runs/<workflow>/params/<file>.yaml.

struct PrepareParams {
  std::int64_t seed = 0;
  std::string preparation;
  GrainsParams grains;
  BoxParams box;
  ContactParams contact;
  IntegratorParams integrator;
  std::optional<RainLikeParams> rain_like;          // present for preparation rain-like
  std::optional<GrainByGrainParams> grain_by_grain;  // present for grain-by-grain
  template <class V>
  void visit(V& v) {
    v("seed", seed, params::between(0, 0x1p62));
    v("preparation", preparation, params::Choices{kPreparations});
    v.section("grains", grains);
    v.section("box", box);
    v.section("contact", contact);
    v.section("integrator", integrator);
    v.section("rain_like", rain_like);
    v.section("grain_by_grain", grain_by_grain);
  }
};

// The model (contact law, time step, scheme) comes with the deposit artifact.
struct EquilibrateParams {
  EquilibriumParams equilibrium;
  template <class V>
  void visit(V& v) {
    v.section("equilibrium", equilibrium);
  }
};

struct OverloadStageParams {
  std::int64_t seed = 0;
  double direction_deg = 0.0;
  EquilibriumParams equilibrium;
  OverloadParams overload;
  template <class V>
  void visit(V& v) {
    v("seed", seed, params::between(0, 0x1p62));
    v("direction_deg", direction_deg, params::open_between(-90.0, 90.0));
    v.section("equilibrium", equilibrium);
    v.section("overload", overload);
  }
};

struct CoarseGrainStageParams {
  CoarseGrainParams coarse_grain;
  template <class V>
  void visit(V& v) {
    v.section("coarse_grain", coarse_grain);
  }
};

struct ElasticFitStageParams {
  std::int64_t seed = 0;  // bootstrap resampling
  ElasticFitParams elastic_fit;
  template <class V>
  void visit(V& v) {
    v("seed", seed, params::between(0, 0x1p62));
    v.section("elastic_fit", elastic_fit);
  }
};

struct ReportStageParams {
  std::string workflow;       // the workflow's name key
  std::string workflow_file;  // the file the plan read, as it was given
  std::string run;            // the run folder's name (runs/<run>)
  std::vector<std::string> preparations;
  std::vector<double> load_directions_deg;
  template <class V>
  void visit(V& v) {
    v("workflow", workflow, params::safe_name());
    v("workflow_file", workflow_file, params::file_path());
    v("run", run, params::file_path());
    v("preparations", preparations, params::Choices{kPreparations});
    v("load_directions_deg", load_directions_deg, params::open_between(-90.0, 90.0));
  }
};

// One parameter file of the plan: its file stem ("prepare-rain-like") and canonical text.
struct StageParamFile {
  std::string stem;
  std::string text;
};
// Every stage parameter file the workflow implies, in a fixed order, for the run folder
// named `run`.
std::vector<StageParamFile> stage_param_files(const Workflow& workflow, const std::string& run);

// Sample folder name: 1 -> "s01", 12 -> "s12", 123 -> "s123".
std::string sample_tag(std::int64_t sample);

// Short name of a load direction for file names: 0 -> "0deg", 45 -> "45deg", 22.5 -> "22.5deg".
std::string direction_tag(double degrees);
// Load directions closer than this are one direction to the tables and the report.
inline constexpr double kMinDirectionSeparationDeg = 1e-3;

// The directions of the load-angle sweep: the load directions and the sweep's, once each,
// in the order of their angles.
std::vector<double> sweep_directions(const Workflow& workflow);

}  // namespace gsr
