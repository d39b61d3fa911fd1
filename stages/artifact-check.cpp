// artifact-check: opens and verifies artifacts (HDF5, format, per-dataset checksums,
// content_sha256) and prints a one-line summary of each. Exit 2 on the first bad one.
#include <iostream>

#include "artifact/reader.hpp"
#include "stage/scaffold.hpp"

int main(int argc, char** argv) {
  const gsr::stage::Spec spec{.name = "artifact-check",
                              .summary = "verify pipeline artifacts (--in FILE...)",
                              .inputs_help = "artifacts to verify",
                              .min_inputs = 1,
                              .needs_params = false,
                              .needs_output = false};
  return gsr::stage::run(argc, argv, spec, [](gsr::stage::Context& ctx) {
    for (const auto& path : ctx.inputs) {
      const auto artifact = gsr::artifact::ArtifactReader::open_any(path);
      std::cout << path.string() << ": ok " << artifact.format() << " v" << artifact.format_version()
                << ", " << artifact.dataset_names().size() << " datasets, content_sha256 "
                << artifact.content_sha256() << '\n';
    }
  });
}
