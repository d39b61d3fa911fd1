// Verlet neighbour list built with cell lists, periodic in x. The list of candidate pairs
// (distance < R_i + R_j + skin at the build, fixed-fixed pairs excluded) is kept sorted by
// (i, j), i < j, and doubles as the contact store: each entry carries the pair's contact
// history, which survives rebuilds by an ordered merge of the old and new lists.
// Rebuild when any disc moved more than skin/2 since the last build.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "dem/contact_law.hpp"
#include "dem/state.hpp"

namespace gsr::dem {

class NeighborList {
 public:
  explicit NeighborList(double skin = 0.0) : skin_(skin) {}

  double skin() const { return skin_; }
  // True when some disc moved more than skin/2 (in x or y combined) since the last build.
  bool needs_rebuild(const ParticleState& s) const;
  // Wraps x into [0, W) (positions q[0] only), rebuilds the candidate pairs and merges the
  // contact history of pairs present before. New pairs get their damping coefficient from p.
  void rebuild(ParticleState& s, const Box& box, const ContactCoefficients& p);

  std::vector<ContactRecord>& pairs() { return pairs_; }
  const std::vector<ContactRecord>& pairs() const { return pairs_; }
  std::size_t rebuild_count() const { return rebuilds_; }

  // Positions at the last build (for an exact save and restore).
  const std::vector<double>& x_ref() const { return x_ref_; }
  const std::vector<double>& y_ref() const { return y_ref_; }
  void restore(std::vector<ContactRecord> pairs, std::vector<double> x_ref,
               std::vector<double> y_ref, std::size_t rebuilds);

 private:
  double skin_;
  std::size_t rebuilds_ = 0;
  std::vector<ContactRecord> pairs_, merged_;
  std::vector<double> x_ref_, y_ref_;
  // Scratch, kept to avoid allocations at every rebuild.
  std::vector<std::uint32_t> cell_start_, cell_members_, cell_of_, fill_;
  struct Candidate {
    std::uint32_t j;
    double shift;
  };
  std::vector<Candidate> row_;
  std::vector<ContactRecord> fresh_;
};

}  // namespace gsr::dem
