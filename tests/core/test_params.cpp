// Typed parameters: validation messages, and the canonical text whose SHA-256 is a
// stage's parameter hash.
#include <doctest/doctest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/error.hpp"
#include "core/sha256.hpp"
#include "core/workflow.hpp"

namespace {

gsr::Workflow parse(const std::string& yaml) {
  return gsr::params::from_yaml<gsr::Workflow>(gsr::params::load_yaml_text(yaml, "test.yaml"), "test.yaml");
}

std::string hash_of(const std::string& yaml) {
  return gsr::sha256_hex(gsr::params::canonical_text(parse(yaml)));
}

// The message of the bad-input error that parsing `yaml` throws.
std::string input_error(const std::string& yaml) {
  try {
    parse(yaml);
  } catch (const gsr::Error& e) {
    CHECK(e.exit_code() == 2);
    return e.what();
  }
  FAIL("no error for: " << yaml);
  return "";
}

const std::string base = R"(
name: t
seed: 5
contact:
  kappa: 1000
  mu: 0.5
  damping: critical-per-pair
grains:
  count: 3600
equilibrium:
  weight_tolerance: 0.0001
  max_steps: 20000000
)";

}  // namespace

TEST_CASE("reordering keys and respelling numbers leaves the parameter hash unchanged") {
  const std::string reordered = R"(
grains: {count: 3.6e3}
equilibrium:
  max_steps: 2e7
  weight_tolerance: 1.0e-4
contact:
  damping: "critical-per-pair"
  mu: 0.50
  kappa: 1.0e+3
seed: 5
name: t
)";
  CHECK(hash_of(base) == hash_of(reordered));
  // Spelling out a default is the same as leaving it out.
  CHECK(hash_of(base) == hash_of(base + "box:\n  layer_aspect_ratio: 4\n"));
}

TEST_CASE("changing any value changes the hash, also to 0 or false") {
  const std::string h = hash_of(base);
  CHECK(hash_of(base + "box:\n  layer_aspect_ratio: 3.999\n") != h);
  CHECK(hash_of(base + "rain_like:\n  initial_speed: 0\n") != h);
  CHECK(hash_of(base + "integrator:\n  scheme: velocity-verlet\n") != h);
  std::string zero_seed = base;
  zero_seed.replace(zero_seed.find("seed: 5"), 7, "seed: 0");
  CHECK(hash_of(zero_seed) != h);
}

TEST_CASE("the canonical text lists every field, reads back to itself, and keeps 0 and false") {
  gsr::Workflow w = parse(base + "rain_like:\n  initial_speed: 0\n");
  const std::string text = gsr::params::canonical_text(w);
  CHECK(text.find("  initial_speed: 0\n") != std::string::npos);
  CHECK(text.find("  kappa: 1000\n") != std::string::npos);
  CHECK(text.find("  weight_tolerance: 1e-04\n") != std::string::npos);  // shortest round-trip form
  CHECK(gsr::params::canonical_text(parse(text)) == text);
}

namespace {
struct Flags {
  bool clip = true;
  template <class V>
  void visit(V& v) {
    v("clip", clip);
  }
};
}  // namespace

TEST_CASE("boolean fields: false is written and distinguished from true") {
  const auto load = [](const std::string& yaml) {
    return gsr::params::from_yaml<Flags>(gsr::params::load_yaml_text(yaml, "f.yaml"), "f.yaml");
  };
  CHECK(gsr::params::canonical_text(load("clip: false\n")) == "clip: false\n");
  CHECK(gsr::params::canonical_text(load("{}\n")) == "clip: true\n");
  CHECK_THROWS_WITH(load("clip: 0\n"), doctest::Contains("not a boolean"));
}

TEST_CASE("validation errors name the file, line, key path, value and what was expected") {
  const std::string unknown = input_error("contact:\n  mu_typo: 0.5\n");
  CHECK(unknown.find("test.yaml:2") != std::string::npos);
  CHECK(unknown.find("contact.mu_typo") != std::string::npos);
  CHECK(unknown.find("unknown key") != std::string::npos);
  CHECK(unknown.find("did you mean 'mu'") != std::string::npos);

  const std::string negative = input_error("grains:\n  count: -3600\n");
  CHECK(negative.find("grains.count") != std::string::npos);
  CHECK(negative.find("got -3600") != std::string::npos);

  CHECK(input_error("contact:\n  mu: -0.5\n").find("contact.mu") != std::string::npos);
  CHECK(input_error("contact:\n  mu: abc\n").find("not a number") != std::string::npos);
  CHECK(input_error("contact:\n  mu: \"0.5\"\n").find("got \"0.5\"") != std::string::npos);
  CHECK(input_error("grains:\n  count: 12.5\n").find("not an integer") != std::string::npos);
  CHECK(input_error("contact: 3\n").find("expected a mapping") != std::string::npos);
  CHECK(input_error("contact:\n  damping: viscous\n").find("one of critical-per-pair, lammps-single") !=
        std::string::npos);
  CHECK(input_error("preparations: [rain-like, rain-like]\n").find("duplicate") != std::string::npos);
  CHECK(input_error("load_directions_deg: [0, 90]\n").find("load_directions_deg[1]") != std::string::npos);
  // A name that would be unsafe on a command line or in a make target is refused.
  CHECK(input_error("name: \"a b; rm -rf x\"\n").find("value not allowed") != std::string::npos);
}

TEST_CASE("malformed YAML reports the line") {
  try {
    gsr::params::load_yaml_text("grains:\n  count: [1, 2\nbox: {\n", "bad.yaml");
    FAIL("no error");
  } catch (const gsr::Error& e) {
    CHECK(e.exit_code() == 2);
    CHECK(std::string(e.what()).find("bad.yaml:") != std::string::npos);
    CHECK(std::string(e.what()).find("malformed YAML") != std::string::npos);
  }
}

TEST_CASE("anchors, aliases and deep nesting are refused before any node is built, in well under a second") {
  const auto refused = [](const std::string& yaml) {
    const auto start = std::chrono::steady_clock::now();
    std::string message;
    try {
      gsr::params::load_yaml_text(yaml, "hostile.yaml");
    } catch (const gsr::Error& e) {
      CHECK(e.exit_code() == 2);
      message = e.what();
    }
    // Not a timing assertion on speed: an unbounded expansion takes seconds to hours.
    CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(1));
    return message;
  };
  CHECK(refused("z: &z [*z]\n").find("hostile.yaml:1") != std::string::npos);
  CHECK(refused("a: &x 1\nb: *x\n").find("hostile.yaml:1") != std::string::npos);
  CHECK(refused("a: 1\nb: *x\n").find("hostile.yaml") != std::string::npos);  // an alias to nothing
  std::string billion = "a: &a [x, x, x, x, x, x, x, x, x]\n";
  for (int level = 1; level <= 8; ++level) {
    const std::string prev = level == 1 ? "a" : "b" + std::to_string(level - 1);
    billion += "b" + std::to_string(level) + ": &b" + std::to_string(level) + " [";
    for (int k = 0; k < 9; ++k) billion += (k ? ", *" : "*") + prev;
    billion += "]\n";
  }
  CHECK(refused(billion).find("anchor") != std::string::npos);
  CHECK(refused("a: " + std::string(40, '[') + std::string(40, ']') + "\n").find("nested too deeply") !=
        std::string::npos);
  // A stray ',' at the top level, which yaml-cpp 0.7 reads as endless empty documents
  // (a fuzzer's finding: the plan hung).
  CHECK(refused("{},,\n").find("more than one YAML document") != std::string::npos);
  CHECK(refused(",\n").find("hostile.yaml") != std::string::npos);
  // An '&' or '*' inside a value is text, not an anchor.
  CHECK_NOTHROW(gsr::params::load_yaml_text("name: \"a&b*c\"\n", "fine.yaml"));
}

TEST_CASE("load directions the report could not tell apart are refused by the plan") {
  const auto workflow_error = [](const std::string& yaml) -> std::string {
    const auto path = std::filesystem::temp_directory_path() / "gsr-test-directions.yaml";
    std::FILE* f = std::fopen(path.c_str(), "w");
    std::fputs(("name: gsr-test-directions\n" + yaml).c_str(), f);
    std::fclose(f);
    std::string message;
    try {
      gsr::load_workflow(path);
    } catch (const gsr::Error& e) {
      CHECK(e.exit_code() == 2);
      message = e.what();
    }
    std::filesystem::remove(path);
    return message;
  };
  CHECK(workflow_error("load_directions_deg: [0, 45, 45.0000001]\n").find("load_directions_deg[2]") != std::string::npos);
  CHECK(workflow_error("load_directions_deg: [0, 45, 45.0000001]\n").find("0.001 degree apart") != std::string::npos);
  CHECK(workflow_error("load_directions_deg: [0, -0.0]\n").find("duplicate load direction") != std::string::npos);
  CHECK(workflow_error("load_directions_deg: [0, 45]\nsweep_directions_deg: [45.0004]\n").find("sweep_directions_deg[0]") !=
        std::string::npos);
  CHECK(workflow_error("load_directions_deg: [0, 45, 45.01]\nsweep_directions_deg: [45, 60]\n").empty());
}

TEST_CASE("stage parameter files carry only what the stage reads") {
  const gsr::Workflow w = parse(base);
  const auto files = gsr::stage_param_files(w, "test");
  const auto find = [&](const std::string& stem) {
    for (const auto& f : files)
      if (f.stem == stem) return f.text;
    FAIL("no parameter file " << stem);
    return std::string();
  };
  CHECK(find("prepare-rain-like").find("rain_like:") != std::string::npos);
  CHECK(find("prepare-rain-like").find("grain_by_grain:") == std::string::npos);
  CHECK(find("coarse-grain").find("contact") == std::string::npos);

  // A coarse-graining change touches only the coarse-grain file.
  gsr::Workflow changed = w;
  changed.coarse_grain.window_over_mean_diameter = 5.0;
  const auto changed_files = gsr::stage_param_files(changed, "test");
  REQUIRE(changed_files.size() == files.size());
  for (std::size_t i = 0; i < files.size(); ++i)
    CHECK((files[i].text != changed_files[i].text) == (files[i].stem == "coarse-grain"));
  // Each stage's file reads back (as its own parameter struct) to the same text.
  const std::string prep = find("prepare-rain-like");
  const auto reread = gsr::params::from_yaml<gsr::PrepareParams>(gsr::params::load_yaml_text(prep, "p"), "p");
  CHECK(gsr::params::canonical_text(reread) == prep);
}

TEST_CASE("the report's parameter file names the workflow file and the run folder") {
  gsr::Workflow w = parse(base);
  w.file = "my runs/w \"1\".yaml";  // spaces and quotes survive the round trip
  for (const auto& f : gsr::stage_param_files(w, "run-2")) {
    if (f.stem != "report") continue;
    const auto r = gsr::params::from_yaml<gsr::ReportStageParams>(gsr::params::load_yaml_text(f.text, "r"), "r");
    CHECK(r.workflow_file == w.file);
    CHECK(r.run == "run-2");
    CHECK(r.workflow == w.name);
    return;
  }
  FAIL("no report parameter file");
}

TEST_CASE("shipped workflows load and have the paper's parameters") {
  const gsr::Workflow paper = gsr::load_workflow(GSR_SOURCE_DIR "/workflows/paper.yaml");
  CHECK(paper.grains.count == 3600);
  CHECK(paper.samples == 8);
  CHECK(paper.contact.kappa == 1000.0);
  CHECK(paper.contact.mu == 0.5);
  CHECK(paper.contact.kt_over_kn == 0.5);
  CHECK(paper.grains.r_max_over_r_min == 2.0);
  CHECK(paper.equilibrium.check_every_steps == 100);
  CHECK(paper.overload.ramp_steps == 10000);
  CHECK(paper.coarse_grain.window_over_mean_diameter == 7.5);
  CHECK(paper.integrator.scheme == "gear4");
  for (const char* name : {"ci", "quick"}) {
    const gsr::Workflow w = gsr::load_workflow(std::string(GSR_SOURCE_DIR "/workflows/") + name + ".yaml");
    CHECK(w.name == name);
    CHECK(w.contact.kappa == paper.contact.kappa);  // same physics, smaller size
  }
}

TEST_CASE("every shipped workflow loads, its name key is its file's stem, and it has golden lists") {
  std::size_t count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(GSR_SOURCE_DIR "/workflows")) {
    if (entry.path().extension() != ".yaml") continue;
    const gsr::Workflow w = gsr::load_workflow(entry.path().string());
    CHECK(w.name == entry.path().stem().string());
    CHECK(std::filesystem::exists(std::filesystem::path(GSR_SOURCE_DIR) / "golden" / w.name / "CONTENT_SHA256"));
    ++count;
  }
  CHECK(count >= 5);
}

TEST_CASE("contact.tangential_spring: rectangle is the key absent, trapezoid is written") {
  const auto with = [](const std::string& line) {
    std::string yaml = base;
    yaml.insert(yaml.find("  damping: critical-per-pair\n"), line);
    return yaml;
  };
  const auto dir = std::filesystem::temp_directory_path();
  const auto write = [&](const std::string& name, const std::string& line) {
    const auto path = dir / ("gsr-spring-" + name + ".yaml");
    std::FILE* f = std::fopen(path.c_str(), "w");
    std::fputs(with(line).c_str(), f);
    std::fclose(f);
    return path;
  };
  // load_workflow, as the plan reads a workflow: it writes the default as the key absent.
  const auto absent = write("absent", ""), rect = write("rect", "  tangential_spring: rectangle\n"),
             trap = write("trap", "  tangential_spring: trapezoid\n");
  const gsr::Workflow a = gsr::load_workflow(absent), r = gsr::load_workflow(rect), t = gsr::load_workflow(trap);
  const auto text = [](gsr::Workflow w) {
    w.file.clear();  // the file name is not the question here
    return gsr::params::canonical_text(w);
  };
  CHECK(text(a).find("tangential_spring") == std::string::npos);
  CHECK(text(r) == text(a));  // the default's parameter files are those without the key
  CHECK(text(t).find("tangential_spring: ") != std::string::npos);
  CHECK(text(t).find("trapezoid") != std::string::npos);
  CHECK(input_error(with("  tangential_spring: midpoint\n")).find("contact.tangential_spring") != std::string::npos);
  for (const auto& p : {absent, rect, trap}) std::filesystem::remove(p);
}

TEST_CASE("contact.normal_law: linear is the key absent, another name is written as it is") {
  const auto dir = std::filesystem::temp_directory_path();
  const auto write = [&](const std::string& name, const std::string& line) {
    std::string yaml = base;
    yaml.insert(yaml.find("  damping: critical-per-pair\n"), line);
    const auto path = dir / ("gsr-normal-" + name + ".yaml");
    std::FILE* f = std::fopen(path.c_str(), "w");
    std::fputs(yaml.c_str(), f);
    std::fclose(f);
    return path;
  };
  const auto absent = write("absent", ""), linear = write("linear", "  normal_law: linear\n"),
             other = write("other", "  normal_law: hertz\n");
  const auto text = [](const std::filesystem::path& p) {
    gsr::Workflow w = gsr::load_workflow(p);
    w.file.clear();
    return gsr::params::canonical_text(w);
  };
  CHECK(text(absent).find("normal_law") == std::string::npos);
  CHECK(text(linear) == text(absent));  // the default's parameter files are those without the key
  CHECK(text(other).find("normal_law: ") != std::string::npos);  // the name is checked by prep
  CHECK(text(other).find("hertz") != std::string::npos);
  for (const auto& p : {absent, linear, other}) std::filesystem::remove(p);
}
