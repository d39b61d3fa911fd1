#include "stage/log.hpp"

#include <iostream>

#include "core/error.hpp"

namespace gsr::stage {

LogLevel parse_log_level(std::string_view text) {
  if (text == "error") return LogLevel::error;
  if (text == "warn") return LogLevel::warn;
  if (text == "info") return LogLevel::info;
  if (text == "debug") return LogLevel::debug;
  throw Error::input("unknown log level", {.key = "--log-level", .value = std::string(text),
                                           .expected = "error, warn, info or debug"});
}

void Logger::write(LogLevel level, std::string_view message) const {
  if (!enabled(level)) return;
  static constexpr const char* names[] = {"error", "warning", "info", "debug"};
  std::cerr << stage_ << ": " << names[static_cast<int>(level)] << ": " << message << '\n';
}

}  // namespace gsr::stage
