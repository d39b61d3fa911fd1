// export: plain CSV of artifacts for other tools (docs/export.md). A deposit or packing
// gives <out>/grains.csv and <out>/contacts.csv (with the contact forces); a profile gives
// <out>/profile.csv. Several inputs go to one folder each under --out, named after the
// input's sample folder and file (e.g. s01-packing/).
#include "formats/schemas.hpp"
#include "artifact/reader.hpp"
#include "artifact/types.hpp"
#include "core/error.hpp"
#include "core/files.hpp"
#include "formats/engine_artifact.hpp"
#include "report/export_csv.hpp"
#include "stage/scaffold.hpp"

int main(int argc, char** argv) {
  const gsr::stage::Spec spec{.name = "export",
                              .summary = "plain CSV of deposit, packing and profile artifacts (grains, contacts with "
                                         "forces, profiles)",
                              .inputs_help = "deposit.h5, packing.h5 or profile-<dir>.h5 files",
                              .min_inputs = 1,
                              .needs_params = false,
                              .output_help = "the output folder (one subfolder per input when there are several)", .output_is_folder = true,
                              .example = "export --in runs/quick/rain-like/s01/packing.h5 --out /tmp/packing"};
  return gsr::stage::run(argc, argv, spec, [](gsr::stage::Context& ctx) {
    for (const auto& path : ctx.inputs) {
      const auto in = gsr::formats::open_any(path);
      std::filesystem::path folder = ctx.output;
      if (ctx.inputs.size() > 1)
        folder /= path.parent_path().filename().string() + "-" + path.stem().string();
      const std::string format = in.format();
      if (format == gsr::artifact::kDepositType.format || format == gsr::artifact::kPackingType.format) {
        const gsr::dem::Engine engine = gsr::dem::read_engine(in);
        gsr::write_text_if_changed(folder / "grains.csv", gsr::report::grains_csv(engine));
        gsr::write_text_if_changed(folder / "contacts.csv", gsr::report::contacts_csv(engine));
      } else if (format == gsr::artifact::kProfileType.format) {
        gsr::write_text_if_changed(folder / "profile.csv", gsr::report::profile_csv(in));
      } else {
        throw gsr::Error::input("not an artifact export knows", {.file = path.string(), .key = "format",
                                                                 .value = format,
                                                                 .expected = "gsr.deposit, gsr.packing or gsr.profile"});
      }
      ctx.log.info("exported " + path.string() + " to " + folder.string());
    }
  });
}
