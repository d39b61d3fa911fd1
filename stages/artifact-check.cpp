// artifact-check: opens and verifies artifacts (HDF5, format, per-dataset checksums,
// content_sha256) and prints a one-line summary of each. Exit 2 on the first bad one.
// --datasets: one line per dataset instead (the golden lists' DATASETS format):
//   <sha256 of the values> <count> <sum |v|> <max |v|> <file>:<dataset>
// --against REF.h5 (one --in): every dataset that differs from REF's, with its first
// differing value (index, both values, relative difference, ulps).
#include <cstdio>
#include <iostream>
#include <string>

#include "formats/schemas.hpp"
#include "artifact/fingerprint.hpp"
#include "artifact/reader.hpp"
#include "core/error.hpp"
#include "stage/scaffold.hpp"

namespace {

std::string exact(double v) {
  char s[40];
  std::snprintf(s, sizeof s, "%.17g", v);
  return s;
}

// Exit status 1 if the artifacts' contents differ.
bool report_differences(const gsr::artifact::ArtifactReader& in, const gsr::artifact::ArtifactReader& ref) {
  bool same = true;
  for (const std::string& name : ref.dataset_names())
    if (!in.has(name)) {
      std::cout << in.path().string() << ":" << name << ": missing (present in " << ref.path().string() << ")\n";
      same = false;
    }
  for (const std::string& name : in.dataset_names()) {
    if (!ref.has(name)) {
      std::cout << in.path().string() << ":" << name << ": not in " << ref.path().string() << "\n";
      same = false;
      continue;
    }
    const auto d = gsr::artifact::first_difference(in, ref, name);
    if (!d) continue;
    same = false;
    if (d->layout_differs) {
      std::cout << in.path().string() << ":" << name << ": other element type or count (" << d->count_a << " vs "
                << d->count_b << " values)\n";
      continue;
    }
    std::cout << in.path().string() << ":" << name << ": first difference at index " << d->index << ": "
              << exact(d->a) << " vs " << exact(d->b) << " (relative " << d->relative << ", " << d->ulps
              << " ulps)\n";
  }
  return same;
}

}  // namespace

int main(int argc, char** argv) {
  bool datasets = false;
  std::string against;
  const gsr::stage::Spec spec{
      .name = "artifact-check",
      .summary = "verify pipeline artifacts (--in FILE...)",
      .inputs_help = "artifacts to verify",
      .min_inputs = 1,
      .needs_params = false,
      .needs_output = false,
      .add_options = [&](auto& o) {
        o.add_options()("datasets", gsr::stage::po::bool_switch(&datasets),
                        "print each dataset's checksum, count, sum |v| and max |v|")(
            "against", gsr::stage::po::value(&against),
            "reference artifact: print the first differing value of every dataset that differs (exit 1 if any)");
      },
      .example = "artifact-check --in runs/quick/rain-like/s01/packing.h5 --datasets"};
  int status = 0;
  const int code = gsr::stage::run(argc, argv, spec, [&](gsr::stage::Context& ctx) {
    if (!against.empty() && ctx.inputs.size() != 1)
      throw gsr::Error::input("--against compares exactly one --in artifact",
                              {.key = "--in", .value = std::to_string(ctx.inputs.size()), .expected = "1"});
    for (const auto& path : ctx.inputs) {
      const auto artifact = gsr::formats::open_any(path, gsr::formats::UnknownFormat::checksums_only);
      if (!against.empty()) {
        if (!report_differences(artifact, gsr::formats::open_any(against, gsr::formats::UnknownFormat::checksums_only))) status = 1;
      } else if (datasets) {
        for (const auto& f : gsr::artifact::fingerprints(artifact))
          std::cout << f.sha256 << ' ' << f.count << ' ' << exact(f.sum_abs) << ' ' << exact(f.max_abs) << ' '
                    << path.string() << ':' << f.name << '\n';
      } else {
        std::cout << path.string() << ": ok " << artifact.format() << " v" << artifact.format_version()
                  << ", " << artifact.dataset_names().size() << " datasets, content_sha256 "
                  << artifact.content_sha256() << '\n';
      }
    }
  });
  return code != 0 ? code : status;
}
