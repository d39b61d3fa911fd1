// Leveled messages on stderr, prefixed with the stage's name.
#pragma once

#include <string>
#include <string_view>

namespace gsr::stage {

enum class LogLevel { error = 0, warn = 1, info = 2, debug = 3 };

// "error", "warn", "info", "debug"; anything else is a bad-input gsr::Error.
LogLevel parse_log_level(std::string_view text);

class Logger {
 public:
  Logger(std::string stage = "", LogLevel level = LogLevel::info)
      : stage_(std::move(stage)), level_(level) {}
  LogLevel level() const { return level_; }
  bool enabled(LogLevel level) const { return level <= level_; }

  void error(std::string_view message) const { write(LogLevel::error, message); }
  void warn(std::string_view message) const { write(LogLevel::warn, message); }
  void info(std::string_view message) const { write(LogLevel::info, message); }
  void debug(std::string_view message) const { write(LogLevel::debug, message); }

 private:
  void write(LogLevel level, std::string_view message) const;
  std::string stage_;
  LogLevel level_;
};

}  // namespace gsr::stage
