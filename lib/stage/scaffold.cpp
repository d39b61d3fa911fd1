#include "stage/scaffold.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "core/eigen_blocking.hpp"
#include "core/error.hpp"
#include "gsr/program_version.hpp"

namespace gsr::stage {
namespace {

constexpr int kExitBadInput = 2;
constexpr int kExitInternal = 1;

int fail(const Spec& spec, const std::string& message, int code) {
  std::cerr << spec.name << ": " << (code == kExitBadInput ? "error: " : "internal error: ") << message
            << '\n';
  return code;
}

// --out is checked before any work: a name, short enough for its temporary (OUT.tmp),
// and nothing the stage reads (Context::check_output_path).
void check_output(const Context& context) {
  std::filesystem::path out = context.output;
  if (out.filename().empty()) out = out.parent_path();  // "runs/ci/" names the folder runs/ci
  if (out.empty() || out.filename().empty())
    throw Error::input("empty output name", {.key = "--out", .value = "'" + out.string() + "'", .expected = "a file name"});
  constexpr std::size_t kNameMax = 255;  // NAME_MAX of Linux file systems
  if (out.filename().string().size() + 4 > kNameMax)
    throw Error::input("output name too long", {.key = "--out", .value = out.filename().string(),
                                                .expected = "at most " + std::to_string(kNameMax - 4) +
                                                            " characters (the temporary adds .tmp)"});
  context.check_output_path(out, "--out", context.spec.output_is_folder);
}

// Same file: device and inode, through symlinks; false when either does not exist.
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
  std::error_code ec;
  const bool same = std::filesystem::equivalent(a, b, ec);
  return !ec && same;
}

}  // namespace

void Context::check_output_path(const std::filesystem::path& path, const std::string& option, bool folder,
                                const std::vector<std::filesystem::path>& also_read) const {
  std::vector<std::filesystem::path> read = inputs;
  read.insert(read.end(), also_read.begin(), also_read.end());
  if (!params_file.empty()) read.push_back(params_file);
  std::filesystem::path temp = path;
  temp += ".tmp";
  std::error_code path_ec;
  const auto canonical_path = std::filesystem::weakly_canonical(path, path_ec);
  for (const auto& in : read) {
    std::error_code in_ec;  // an input such as /dev/fd/63 (a shell's <(...)) has no canonical path
    const auto canonical_in = std::filesystem::weakly_canonical(in, in_ec);
    if (same_file(path, in) || same_file(temp, in) || (!path_ec && !in_ec && canonical_path == canonical_in))
      throw Error::input("the output would overwrite a file the stage reads",
                         {.key = option, .value = path.string() + (same_file(temp, in) ? " (its temporary .tmp)" : ""),
                          .expected = "a path that is none of the inputs or the parameter file (" + in.string() + ")"});
  }
  std::error_code ec;
  const auto status = std::filesystem::symlink_status(path, ec);
  if (ec || !std::filesystem::exists(status)) return;
  const auto target = std::filesystem::status(path, ec);
  const bool fits = folder ? std::filesystem::is_directory(target) : std::filesystem::is_regular_file(target);
  if (!fits)
    throw Error::input(folder ? "the output exists and is not a folder" : "the output exists and is not a regular file",
                       {.key = option, .value = path.string(),
                        .expected = folder ? "a folder or a new name" : "a regular file or a new name"});
}

int run(int argc, char** argv, const Spec& spec, const std::function<void(Context&)>& body) {
  po::options_description options("Options");
  // clang-format off
  options.add_options()
      ("help,h", "print this help and exit")
      ("version", "print the program version and exit")
      ("params,p", po::value<std::string>(), spec.params_help.c_str());
  if (spec.max_inputs > 0)
    options.add_options()("in,i", po::value<std::vector<std::string>>()->multitoken(), spec.inputs_help.c_str());
  options.add_options()
      ("out,o", po::value<std::string>(), spec.output_help.c_str())
      ("log-level", po::value<std::string>()->default_value("info"), "error, warn, info or debug");
  // clang-format on
  if (spec.add_options) spec.add_options(options);

  Context context{.spec = spec};
  try {
    const po::parsed_options parsed = po::command_line_parser(argc, argv).options(options).run();
    const auto stray = po::collect_unrecognized(parsed.options, po::include_positional);
    if (!stray.empty()) return fail(spec, "unexpected argument '" + stray.front() + "' (see --help)", kExitBadInput);
    po::store(parsed, context.options);
    // --help and --version answer before the checks of required options (notify).
    if (!context.options.count("help") && !context.options.count("version")) po::notify(context.options);
  } catch (const po::error& e) {
    return fail(spec, std::string(e.what()) + " (see --help)", kExitBadInput);
  }
  const auto& vm = context.options;
  if (vm.count("help")) {
    std::cout << spec.name << ": " << spec.summary << "\n\nusage: " << spec.name
              << (spec.needs_params ? " --params FILE" : "") << (spec.max_inputs > 0 ? " --in FILE..." : "")
              << (spec.needs_output ? " --out FILE" : "") << " [options]\n\n"
              << options << (spec.example.empty() ? "" : "\nExample:\n  " + spec.example + "\n")
              << "\nExit codes: 0 success, 2 bad input, 1 internal failure.\n";
    return 0;
  }
  if (vm.count("version")) {
    std::cout << spec.name << " " << GSR_PROGRAM_VERSION << '\n';
    return 0;
  }

  try {
    context.log = Logger(spec.name, parse_log_level(vm["log-level"].as<std::string>()));
    if (vm.count("params")) context.params_file = vm["params"].as<std::string>();
    else if (spec.needs_params) throw Error::input("missing option", {.key = "--params", .expected = "a parameter file"});
    if (vm.count("in"))
      for (const auto& in : vm["in"].as<std::vector<std::string>>()) context.inputs.emplace_back(in);
    if (context.inputs.size() < spec.min_inputs || context.inputs.size() > spec.max_inputs)
      throw Error::input("wrong number of inputs",
                         {.key = "--in", .value = std::to_string(context.inputs.size()),
                          .expected = spec.max_inputs == spec.min_inputs
                                          ? std::to_string(spec.min_inputs)
                                          : "at least " + std::to_string(spec.min_inputs)});
    if (vm.count("out")) context.output = vm["out"].as<std::string>();
    else if (spec.needs_output) throw Error::input("missing option", {.key = "--out", .expected = "an output file"});
    if (vm.count("out")) check_output(context);

    pin_eigen_blocking();  // the same product blocking on every CPU (core/eigen_blocking.hpp)
    body(context);
    // A table printed to a file on a full disk fails only here, at the flush: without this
    // check the stage would exit 0 and make would keep the truncated table.
    std::cout.flush();
    if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout))
      throw Error::internal("cannot write the standard output (disk full?)", {.key = "standard output"});
    return 0;
  } catch (const Error& e) {
    return fail(spec, e.what(), e.exit_code());
  } catch (const std::exception& e) {
    return fail(spec, e.what(), kExitInternal);
  }
}

}  // namespace gsr::stage
