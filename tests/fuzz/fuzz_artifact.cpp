// libFuzzer target: the readers of one artifact kind (GSR_FUZZ_FORMAT, "gsr.fit") on
// artifacts of the ci run edited by the input (edit_program.hpp) and resealed. Whatever
// the edits, a reader either returns or refuses with a bad-input gsr::Error that names
// the file and the dataset or attribute; a crash, a sanitizer report, an internal error
// or any other exception is a finding. The consumers' first steps run too (an engine
// built from a deposit or packing), since that is where a garbage value would bite.
//   GSR_FUZZ_BASES=a.h5:b.h5 fuzz_response [libFuzzer options] [corpus folders]
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "artifact/reader.hpp"
#include "core/error.hpp"
#include "dem/engine.hpp"
#include "formats/engine_artifact.hpp"
#include "formats/fit_artifact.hpp"
#include "formats/packing_artifact.hpp"
#include "formats/profile_artifact.hpp"
#include "formats/response_artifact.hpp"
#include "formats/schemas.hpp"
#include "fuzz/edit_program.hpp"
#include "fuzz/finding.hpp"

#ifndef GSR_FUZZ_FORMAT
#error "GSR_FUZZ_FORMAT names the artifact format this target fuzzes"
#endif

namespace {

namespace art = gsr::artifact;

struct Base {
  gsr::test_support::ArtifactCopy copy;
  std::vector<std::string> names;  // path components of its names
  std::vector<std::string> peak_directions;  // a fit's direction tags, as a consumer knows them
};

std::vector<Base> bases;
std::filesystem::path work_file;

[[noreturn]] void finding(const std::string& what) { gsr::fuzz::finding(GSR_FUZZ_FORMAT, what); }

std::vector<std::string> peak_directions_of(const gsr::test_support::ArtifactCopy& copy) {
  std::vector<std::string> dirs;
  const std::string head = "peaks/raw/", tail = "/value";
  for (const auto& d : copy.datasets)
    if (d.name.starts_with(head) && d.name.ends_with(tail))
      dirs.push_back(d.name.substr(head.size(), d.name.size() - head.size() - tail.size()));
  return dirs;
}

// Everything a consumer of this kind reads, as it reads it.
void read_as_consumers_do(const std::filesystem::path& path, const Base& base) {
  const std::string format = GSR_FUZZ_FORMAT;
  const art::ArtifactReader in = gsr::formats::open(path, {format, base.copy.type.version});
  if (format == "gsr.deposit" || format == "gsr.packing") {
    const gsr::dem::Engine engine = gsr::dem::read_engine(in);
    if (format == "gsr.packing") (void)gsr::equilibrium::read_microstructure(in);
  } else if (format == "gsr.response") {
    (void)gsr::response::read_response(in);
    (void)gsr::response::read_response_audit(in);
    (void)gsr::response::read_figure7(in);
  } else if (format == "gsr.profile") {
    (void)gsr::analysis::read_measured_profile(in);
    (void)gsr::analysis::read_scaled_profile(in);
    (void)gsr::analysis::read_sample_rows(in);
    (void)gsr::analysis::read_sample_numbers(in);
    (void)gsr::analysis::read_profile_for_fit(path);
  } else if (format == "gsr.fit") {
    (void)gsr::analysis::read_fit(in);
    for (const char* estimator : {"raw", "orthotropic"})
      for (const std::string& dir : base.peak_directions) (void)gsr::analysis::read_peaks(in, estimator, dir);
    (void)gsr::analysis::fit_curve_directions(in, "joint");
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  art::ArtifactReader::set_crash_guard(false);  // a crash must be seen, not survived
  const char* list = std::getenv("GSR_FUZZ_BASES");
  if (!list || !*list) finding("GSR_FUZZ_BASES names no artifact (a ':'-separated list of " GSR_FUZZ_FORMAT " files)");
  std::string rest = list;
  while (!rest.empty()) {
    const std::size_t colon = rest.find(':');
    const std::string file = rest.substr(0, colon);
    rest = colon == std::string::npos ? "" : rest.substr(colon + 1);
    if (file.empty()) continue;
    Base b{.copy = gsr::test_support::read_copy(file)};
    if (b.copy.type.format != GSR_FUZZ_FORMAT) finding(file + " is a " + b.copy.type.format);
    b.names = gsr::fuzz::name_parts(b.copy);
    b.peak_directions = peak_directions_of(b.copy);
    bases.push_back(std::move(b));
  }
  const char* tmp = std::getenv("TMPDIR");
  work_file = std::filesystem::path(tmp && *tmp ? tmp : "/tmp") /
              ("gsr-fuzz-" + std::to_string(::getpid()) + "-" + std::string(GSR_FUZZ_FORMAT) + ".h5");
  // The bases as they are must read: otherwise every finding would be noise.
  for (const Base& b : bases) {
    gsr::test_support::write_copy(b.copy, work_file);
    read_as_consumers_do(work_file, b);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  gsr::fuzz::ByteStream in(data, size);
  const Base& base = bases[in.byte() % bases.size()];
  gsr::test_support::ArtifactCopy copy = base.copy;
  gsr::fuzz::apply_edits(copy, in, base.names);
  try {
    gsr::test_support::write_copy(copy, work_file);
  } catch (const std::exception&) {
    return 0;  // not writable as an artifact (a name HDF5 refuses, a clash): nothing to read
  }
  gsr::fuzz::expect_accepted_or_refused(GSR_FUZZ_FORMAT, work_file, [&] { read_as_consumers_do(work_file, base); });
  return 0;
}
