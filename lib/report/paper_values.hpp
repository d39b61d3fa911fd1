// The numbers of Atman et al. 2005 that the tables compare with, in one place. Values with
// an error are written as the paper gives them, "0.820(2)" (the error in the last digits);
// "about 1.1" is a value the paper states without one; other text is a qualitative
// statement; "-" means the paper gives nothing for it.
#pragma once

#include <string>

namespace gsr::report {

struct PaperPreparationValues {
  const char* phi;  // bulk solid fraction
  const char* z;    // contacts per grain
  const char* nu;   // plane-strain Poisson ratio of the isotropic fit
};

inline PaperPreparationValues paper_values(const std::string& preparation) {
  if (preparation == "rain-like") return {"0.820(2)", "3.39(1)", "0.28(2)"};
  if (preparation == "grain-by-grain") return {"0.812(4)", "3.517(8)", "0.25(2)"};
  return {"-", "-", "-"};
}

// "the amplitude of the shear maximum is typically 10 % larger in the more anisotropic
// case (GG)", for its two load directions (0 and 45 degrees).
inline const char* const kPaperShearMaximumRatio = "about 1.1";
// "The sigma_zz profiles measured from the RL or the GG procedures are distinct but close."
inline const char* const kPaperNormalStressComparison = "distinct but close";

}  // namespace gsr::report
