// The tables of profile-table: the response profiles (profile-<dir>.h5) as gnuplot tables
// <preparation>-<dir>.dat with columns
//   x/h  h sigma_zz/F0  error  h sigma_xz/F0  error   (errors: standard error over samples)
// under a header line that gives the samples, overloads and window (the figures quote it),
// and a Markdown summary (overload counts, h, l, the sigma_xz extrema); fit.h5 inputs
// (elastic-fit) add <preparation>-fit-<dir>.dat theory curves and a table of nu.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace gsr::report {

struct ProfileTables {
  std::string summary;                        // Markdown, for stdout
  std::map<std::string, std::string> tables;  // file name -> gnuplot table
};

// Every input read and checked before anything is returned: profile-<dir>.h5 or fit.h5
// files, anything else a bad-input error.
ProfileTables profile_tables(const std::vector<std::filesystem::path>& inputs);

}  // namespace gsr::report
