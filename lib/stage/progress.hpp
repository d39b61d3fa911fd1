// Progress of a long loop on stderr: a bar with rate and ETA when stderr is a terminal,
// otherwise one line every few seconds (for logs). Wall-clock time is only used for
// display; nothing of it reaches an artifact.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace gsr::stage {

class Progress {
 public:
  // `total` = 0: unknown (no ETA, e.g. "until equilibrium"). `work_exponent` p: the work
  // done up to item k grows like k^p, so the ETA is elapsed * ((total / done)^p - 1):
  // 1 for items of equal cost, 2 for a grain-by-grain pile, whose k-th grain costs about k.
  Progress(std::string label, std::uint64_t total, double work_exponent = 1.0, bool enabled = true);
  ~Progress();

  // Cheap to call every step: prints only when a refresh is due.
  void update(std::uint64_t done, const std::string& status = "");
  // True when the next update() would print: lets a caller skip building its status.
  bool due() const;
  // Prints the final state and a newline.
  void finish(const std::string& status = "");

  // The text of one report, for tests: "label 40/100 (40.0%) 12.5/s ETA 5s status".
  static std::string format(const std::string& label, std::uint64_t done, std::uint64_t total,
                            double elapsed_seconds, const std::string& status, bool bar,
                            double work_exponent = 1.0);

 private:
  void print(std::uint64_t done, const std::string& status, bool final);
  std::string label_;
  std::uint64_t total_;
  double work_exponent_;
  bool enabled_;
  bool terminal_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
  std::uint64_t last_done_ = 0;
};

}  // namespace gsr::stage
