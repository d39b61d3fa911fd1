// Test fixture: writes a small artifact to argv[1] and prints the file offset of the
// raw data of dataset 'state/x' (so a shell test can damage it).
#include <hdf5.h>

#include <iostream>
#include <vector>

#include "stage/tool_help.hpp"
#include "artifact/writer.hpp"

const char* const kUsage = R"(write_test_artifact: a test fixture. Writes a small artifact (format gsr.test, one
dataset 'state/x' of 512 values) to OUT and prints the file offset of that dataset's raw
data, so that a shell test can damage it.

usage: write_test_artifact OUT
)";

int main(int argc, char** argv) {
  if (gsr::stage::answered_help_or_version(argc, argv, kUsage)) return 0;
  if (argc != 2) return 2;
  {
    gsr::artifact::ArtifactWriter out(argv[1], {"gsr.test", 1}, {.stage = "fixture"});
    out.write<double>("state/x", std::vector<double>(512, 0.25), "length", "positions");
    out.commit();
  }
  hid_t file = H5Fopen(argv[1], H5F_ACC_RDONLY, H5P_DEFAULT);
  hid_t set = H5Dopen2(file, "state/x", H5P_DEFAULT);
  std::cout << H5Dget_offset(set) << '\n';
  H5Dclose(set);
  H5Fclose(file);
  return 0;
}
