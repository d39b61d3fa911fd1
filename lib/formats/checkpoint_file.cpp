#include "formats/checkpoint_file.hpp"

#include <system_error>
#include <variant>

#include "formats/schemas.hpp"
#include "gsr/program_version.hpp"

namespace gsr::formats {
namespace {

std::string text_of(const artifact::AttributeValue& v) {
  return std::visit(
      [](const auto& x) {
        if constexpr (std::is_same_v<std::decay_t<decltype(x)>, std::string>) return x;
        else return std::to_string(x);
      },
      v);
}

}  // namespace

CheckpointFile::CheckpointFile(std::filesystem::path path, artifact::ArtifactType kind, artifact::Provenance provenance,
                               std::vector<Identity> identity, std::chrono::steady_clock::duration interval,
                               const std::string& start)
    : path_(std::move(path)), kind_(std::move(kind)), provenance_(std::move(provenance)), identity_(std::move(identity)),
      interval_(interval), last_(std::chrono::steady_clock::now()) {
  std::error_code ec;
  if (!std::filesystem::exists(path_, ec)) {
    note_ = "no checkpoint at " + path_.string() + ": " + start;
    return;
  }
  artifact::ArtifactReader in = formats::open(path_, kind_);
  std::string other;
  if (in.text("parameters") != provenance_.parameters) other = "other parameters";
  for (const Identity& id : identity_) {
    if (!other.empty()) break;
    const auto& found = in.attributes().at(id.attribute);  // the schema requires it
    if (found != id.value) other = id.other.empty() ? id.attribute + " " + text_of(found) : id.other;
  }
  if (other.empty() && in.text("program_version") != GSR_PROGRAM_VERSION) other = "program " + in.text("program_version");
  if (!other.empty()) {
    note_ = "the checkpoint " + path_.string() + " is of " + other + ", not used: " + start;
    return;
  }
  found_.emplace(std::move(in));
  note_ = "resuming from the checkpoint " + path_.string();
}

void CheckpointFile::save(const std::function<void(artifact::ArtifactWriter&)>& contents) {
  artifact::ArtifactWriter out(path_, kind_, provenance_);
  for (const Identity& id : identity_) out.attribute(id.attribute, id.value);
  contents(out);
  out.commit();
  last_ = std::chrono::steady_clock::now();
}

void CheckpointFile::remove() const {
  std::error_code ec;
  std::filesystem::remove(path_, ec);
  std::filesystem::remove(path_.string() + ".tmp", ec);  // a save cut short by the interruption
}

}  // namespace gsr::formats
