#include "common/log.hpp"

#include <unistd.h>

#include <cstdio>

namespace tweezers::common {

std::optional<LogLevel> parse_log_level(std::string_view text) {
  if (text == "debug") return LogLevel::kDebug;
  if (text == "info") return LogLevel::kInfo;
  if (text == "warn" || text == "warning") return LogLevel::kWarn;
  if (text == "error") return LogLevel::kError;
  if (text == "off") return LogLevel::kOff;
  return std::nullopt;
}

Logger::Logger(std::string name, LogLevel level) : name_(std::move(name)), level_(level) {}

void Logger::vlog(LogLevel level, const char* fmt, va_list args) const {
  if (!enabled(level)) return;
  static constexpr const char* kTags[] = {"debug", "info", "warn", "error"};
  char line[2048];
  int n =
      std::snprintf(line, sizeof line, "[%s] %s: ", kTags[static_cast<int>(level)], name_.c_str());
  if (n < 0) return;
  if (static_cast<size_t>(n) < sizeof line) {
    const int m = std::vsnprintf(line + n, sizeof line - static_cast<size_t>(n), fmt, args);
    if (m > 0) n += m;
  }
  if (static_cast<size_t>(n) >= sizeof line - 1) n = static_cast<int>(sizeof line) - 2;
  line[n++] = '\n';
  // A failed write to stderr has nowhere to be reported.
  [[maybe_unused]] const ssize_t written = ::write(STDERR_FILENO, line, static_cast<size_t>(n));
}

#define TWEEZERS_LOG_METHOD(method, level)          \
  void Logger::method(const char* fmt, ...) const { \
    va_list args;                                   \
    va_start(args, fmt);                            \
    vlog(level, fmt, args);                         \
    va_end(args);                                   \
  }
TWEEZERS_LOG_METHOD(debug, LogLevel::kDebug)
TWEEZERS_LOG_METHOD(info, LogLevel::kInfo)
TWEEZERS_LOG_METHOD(warn, LogLevel::kWarn)
TWEEZERS_LOG_METHOD(error, LogLevel::kError)
#undef TWEEZERS_LOG_METHOD

}  // namespace tweezers::common
