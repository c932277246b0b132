#pragma once
// Levelled logging to stderr. A Logger is passed around (no global logger); each line
// is "2026-12-20T11:22:01.123456Z [level] name: message" (UTC wall clock, ISO 8601)
// written with one write(2) so lines of processes sharing a terminal do not interleave
// mid-line.
#include <cstdarg>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace tweezers::common {

enum class LogLevel { kDebug = 0, kInfo = 1, kWarn = 2, kError = 3, kOff = 4 };

// "debug", "info", "warn", "error", "off" -> level; nullopt for anything else.
std::optional<LogLevel> parse_log_level(std::string_view text);

// Writes the wall-clock time as ISO 8601 UTC with microseconds ("...T11:22:01.123456Z",
// 27 characters) into out; returns what snprintf returns. No allocation.
int format_log_time(char* out, std::size_t size) noexcept;

class Logger {
 public:
  explicit Logger(std::string name, LogLevel level = LogLevel::kInfo);

  void set_level(LogLevel level) { level_ = level; }
  LogLevel level() const { return level_; }
  const std::string& name() const { return name_; }
  bool enabled(LogLevel level) const { return level >= level_; }

  void debug(const char* fmt, ...) const __attribute__((format(printf, 2, 3)));
  void info(const char* fmt, ...) const __attribute__((format(printf, 2, 3)));
  void warn(const char* fmt, ...) const __attribute__((format(printf, 2, 3)));
  void error(const char* fmt, ...) const __attribute__((format(printf, 2, 3)));

 private:
  void vlog(LogLevel level, const char* fmt, va_list args) const;
  std::string name_;
  LogLevel level_;
};

}  // namespace tweezers::common
