#include "stage/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iostream>

namespace gsr::stage {
namespace {

std::string duration_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const auto s = static_cast<long long>(seconds + 0.5);
  char buffer[32];
  if (s >= 3600) std::snprintf(buffer, sizeof buffer, "%lldh%02lldm", s / 3600, (s % 3600) / 60);
  else if (s >= 60) std::snprintf(buffer, sizeof buffer, "%lldm%02llds", s / 60, s % 60);
  else std::snprintf(buffer, sizeof buffer, "%llds", s);
  return buffer;
}

}  // namespace

Progress::Progress(std::string label, std::uint64_t total, double work_exponent, bool enabled)
    : label_(std::move(label)),
      total_(total),
      work_exponent_(work_exponent),
      enabled_(enabled),
      terminal_(isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

Progress::~Progress() {
  if (enabled_ && terminal_ && !finished_ && last_done_ > 0) std::cerr << '\n';
}

std::string Progress::format(const std::string& label, std::uint64_t done, std::uint64_t total,
                             double elapsed, const std::string& status, bool bar, double work_exponent) {
  const double rate = elapsed > 0 ? static_cast<double>(done) / elapsed : 0.0;
  std::string text = label + " ";
  char buffer[96];
  if (total > 0) {
    const double fraction = std::min(1.0, static_cast<double>(done) / static_cast<double>(total));
    if (bar) {
      constexpr int width = 24;
      const int filled = static_cast<int>(fraction * width);
      text += "[" + std::string(filled, '#') + std::string(width - filled, '.') + "] ";
    }
    const double left = done > 0 && elapsed > 0
                            ? elapsed * (std::pow(static_cast<double>(total) / static_cast<double>(done), work_exponent) - 1.0)
                            : NAN;
    std::snprintf(buffer, sizeof buffer, "%llu/%llu (%.1f%%) %.4g/s ETA %s",
                  static_cast<unsigned long long>(done), static_cast<unsigned long long>(total),
                  100.0 * fraction, rate, duration_text(left < 0.0 ? 0.0 : left).c_str());
  } else {
    std::snprintf(buffer, sizeof buffer, "%llu %.4g/s elapsed %s", static_cast<unsigned long long>(done),
                  rate, duration_text(elapsed).c_str());
  }
  text += buffer;
  if (!status.empty()) text += " " + status;
  return text;
}

void Progress::print(std::uint64_t done, const std::string& status, bool final) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const std::string text = format(label_, done, total_, elapsed, status, terminal_, work_exponent_);
  if (terminal_) std::cerr << "\r\033[K" << text << (final ? "\n" : "") << std::flush;
  else std::cerr << text << '\n';
}

bool Progress::due() const {
  const auto interval = terminal_ ? std::chrono::milliseconds(200) : std::chrono::milliseconds(5000);
  return enabled_ && std::chrono::steady_clock::now() - last_print_ >= interval;
}

void Progress::update(std::uint64_t done, const std::string& status) {
  last_done_ = done;
  if (!due()) return;
  last_print_ = std::chrono::steady_clock::now();
  print(done, status, false);
}

void Progress::finish(const std::string& status) {
  if (finished_) return;
  finished_ = true;
  if (enabled_) print(last_done_, status, true);
}

}  // namespace gsr::stage
