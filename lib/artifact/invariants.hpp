// What the consumers of each artifact kind rely on beyond its checksums: values finite,
// lengths, radii, forces and thicknesses positive, flags 0 or 1, Poisson ratios and angles
// in range. A file whose checksums were recomputed after an edit ("resealed") passes
// the checksum test; these checks refuse what no stage could have written, before any
// consumer uses it. ArtifactReader::open applies them to every artifact it opens; the
// rules are a table per format in invariants.cpp (docs/artifacts.md lists them).
#pragma once

namespace gsr::artifact {

class ArtifactReader;

// Throws a bad-input gsr::Error naming the file, the dataset or attribute, the element
// and its value, and what was expected. Formats without rules pass.
void check_invariants(const ArtifactReader& artifact);

}  // namespace gsr::artifact
