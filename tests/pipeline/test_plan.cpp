#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "core/error.hpp"
#include "pipeline/plan.hpp"

namespace {

const std::filesystem::path kCi = GSR_SOURCE_DIR "/workflows/ci.yaml";

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const gsr::Error& e) {
    CHECK(e.exit_code() == 2);
    return e.what();
  }
  return "(no error)";
}

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

TEST_CASE("plan --set: overrides go through the workflow's checks and name themselves") {
  const gsr::Workflow w = gsr::load_workflow(kCi, {"contact.mu=0.4", "grain_by_grain.hold.depth_over_d_max=6",
                                                    "load_directions_deg=[0,30]"});
  CHECK(w.contact.mu == 0.4);
  REQUIRE(w.grain_by_grain.hold);  // a section the file does not have
  CHECK(w.grain_by_grain.hold->depth_over_d_max == 6.0);
  CHECK(w.load_directions_deg == std::vector<double>{0.0, 30.0});
  CHECK(w.grains.count == 120);  // the rest is the file's
  CHECK(error_of([] { gsr::load_workflow(kCi, {"contact.mu_typo=1"}); }) ==
        "--set contact.mu_typo=1: contact.mu_typo: unknown key (expected one of damping, damping_ratio, kappa, "
        "kt_over_kn, mu, normal_law, tangential_law, tangential_spring; did you mean 'mu'?)");
  CHECK(error_of([] { gsr::load_workflow(kCi, {"grains.count=-3"}); }).starts_with("--set grains.count=-3: grains.count: value out of range (got -3"));
  CHECK(error_of([] { gsr::load_workflow(kCi, {"contact.mu"}); }).starts_with("--set: not a key=value override"));
  CHECK(error_of([] { gsr::load_workflow(kCi, {"contact..mu=1"}); }).starts_with("--set: an empty key"));
  CHECK(error_of([] { gsr::load_workflow(kCi, {"seed.x=1"}); }).find("not a section") != std::string::npos);
}

TEST_CASE("plan subsets: plan.mk lists the subset in the workflow's order; bad values name the option") {
  const gsr::Workflow w = gsr::load_workflow(kCi);
  using gsr::pipeline::parse_subset;
  const auto s = parse_subset(w, "2,1", "grain-by-grain", "45");
  CHECK(s.samples == std::vector<std::int64_t>{1, 2});
  const std::string mk = gsr::pipeline::plan_makefile(w, s);
  CHECK(mk.find("PLAN_PREPARATIONS := grain-by-grain\n") != std::string::npos);
  CHECK(mk.find("PLAN_SAMPLES := s01 s02\n") != std::string::npos);
  CHECK(mk.find("PLAN_DIRECTIONS := 45deg\n") != std::string::npos);
  CHECK(parse_subset(w, "1", "", "").samples == std::vector<std::int64_t>{1});  // a count
  CHECK(parse_subset(w, "2-2", "", "").samples == std::vector<std::int64_t>{2});
  CHECK(parse_subset(w, "", "", "").empty());
  CHECK(error_of([&] { parse_subset(w, "3", "", ""); }).starts_with("--samples: sample count out of range (got 3"));
  CHECK(error_of([&] { parse_subset(w, "1,3", "", ""); }).starts_with("--samples: sample out of range (got 1,3"));
  CHECK(error_of([&] { parse_subset(w, "1,", "", ""); }).starts_with("--samples: not a sample list"));
  CHECK(error_of([&] { parse_subset(w, "", "rain", ""); }).starts_with("--preparations: not a preparation of workflow ci (got rain"));
  CHECK(error_of([&] { parse_subset(w, "", "", "0,30"); }).starts_with("--directions: not a load direction of workflow ci (got 30"));
}

TEST_CASE("plan subsets: the parameter files stay; the subset record appears with a subset and stays") {
  const auto run = std::filesystem::temp_directory_path() / "gsr-test-plan-subset" / "ci";
  std::filesystem::remove_all(run.parent_path());
  const gsr::Workflow w = gsr::load_workflow(kCi);
  gsr::pipeline::write_plan(w, run);
  CHECK_FALSE(std::filesystem::exists(run / gsr::pipeline::kSubsetFile));  // planned whole: as the goldens
  const auto subset = gsr::pipeline::parse_subset(w, "1", "rain-like", "0");
  const auto r = gsr::pipeline::write_plan(w, run, subset);
  REQUIRE(r.written.size() == 2);  // plan.mk and the record, no parameter file
  CHECK(r.written[0].filename() == "plan.mk");
  CHECK(read(run / gsr::pipeline::kSubsetFile).find("samples: s01\npreparations: rain-like\ndirections: 0deg\n") != std::string::npos);
  CHECK(gsr::pipeline::write_plan(w, run, subset).written.empty());
  const auto back = gsr::pipeline::write_plan(w, run);  // whole again: the record says so
  REQUIRE(back.written.size() == 2);
  CHECK(read(run / gsr::pipeline::kSubsetFile).find("samples: s01 s02\n") != std::string::npos);
  CHECK(gsr::pipeline::write_plan(w, run).written.empty());
  std::filesystem::remove_all(run.parent_path());
}
