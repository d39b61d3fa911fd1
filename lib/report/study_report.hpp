// report.md of a workflow: the paper's numbers beside ours (solid fraction, contact
// number, nu of the elastic fits with their uncertainties and chi^2, the sigma_xz maxima
// and their ratio GG / RL, overload counts), the figures, the parameter files and the
// content checksums of every input artifact.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace gsr::report {

struct StudyInputs {
  std::string workflow;       // the workflow's name key
  std::string workflow_file;  // the file the plan read ("" if unknown)
  std::string run;            // the run folder's name ("" if unknown)
  std::vector<std::filesystem::path> artifacts;    // packing.h5, profile-*.h5, fit.h5 (any order)
  std::vector<std::filesystem::path> parameter_files;
  std::filesystem::path relative_to;               // paths in the report are relative to this
};

std::string study_report(const StudyInputs& in);

// The headline of `make figure9` from the two preparations' fit.h5: the GG / RL ratios of
// the shear maxima at the paper's directions (0, 45 degrees) the fits have, by both
// estimators, with their verdicts against the paper's 10 % (gg_rl_claim.hpp).
std::string headline_of_fits(const std::vector<std::filesystem::path>& fits);

}  // namespace gsr::report
