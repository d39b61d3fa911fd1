// The preparation protocols by name: what `prepare` runs for each name of the workflow's
// `preparations` (core/workflow.hpp, kPreparations). A name without a protocol is an
// input error. Adding a protocol: its library call in prep/, one entry in protocols.cpp,
// its name in kPreparations (a unit test checks that the two lists agree).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/workflow.hpp"
#include "dem/engine.hpp"
#include "prep/grain_by_grain.hpp"

namespace gsr::prep {

// What a protocol hands to equilibrate (deposit.h5): the engine state and model, the steps
// the protocol itself integrated, and a line for the log on what it cost.
struct Deposit {
  dem::EngineSnapshot snapshot;
  dem::EngineParams model;
  std::uint64_t steps = 0;
  std::string cost_note;  // empty: nothing to say
};

// Progress of a long protocol: units done of `total`, the cost of a unit growing like
// (units done)^work_exponent, and a short note ("step 123400").
struct ProgressReport {
  std::uint64_t total = 0;
  double work_exponent = 1.0;
  std::function<void(std::uint64_t done, const std::string& note)> update;
};

struct Protocol {
  std::string name;
  std::string section;  // the workflow section it needs ("rain_like", "grain_by_grain")
  std::function<bool(const PrepareParams&)> has_section;
  // The units of progress of this protocol under these parameters (0: no progress line).
  std::function<ProgressReport(const PrepareParams&)> progress_units;
  // The checkpoints are those of a grain-by-grain deposition; rain-like has none.
  std::function<Deposit(const PrepareParams&, std::int64_t sample, const ProgressReport& progress,
                        const DepositionCheckpoints& checkpoints)>
      run;
};

const std::vector<Protocol>& protocols();
// The protocol of that name; Error::input naming the key `preparation` if there is none,
// or if the workflow section it needs is missing (file: the parameter file, for the message).
const Protocol& protocol_for(const PrepareParams& params, const std::string& file);

}  // namespace gsr::prep
