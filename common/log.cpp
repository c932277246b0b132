#include "common/log.hpp"

#include <unistd.h>

#include <cstdio>
#include <ctime>

namespace tweezers::common {

std::optional<LogLevel> parse_log_level(std::string_view text) {
  if (text == "debug") return LogLevel::kDebug;
  if (text == "info") return LogLevel::kInfo;
  if (text == "warn" || text == "warning") return LogLevel::kWarn;
  if (text == "error") return LogLevel::kError;
  if (text == "off") return LogLevel::kOff;
  return std::nullopt;
}

int format_log_time(char* out, std::size_t size) noexcept {
  // The host's wall clock (not the pipeline's time base), so a log line can be matched
  // with other machines' logs and with what happened outside.
  timespec ts{};
  ::clock_gettime(CLOCK_REALTIME, &ts);
  std::tm tm{};
  ::gmtime_r(&ts.tv_sec, &tm);
  return std::snprintf(out, size, "%04d-%02d-%02dT%02d:%02d:%02d.%06ldZ", tm.tm_year + 1900,
                       tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec,
                       ts.tv_nsec / 1000);
}

Logger::Logger(std::string name, LogLevel level) : name_(std::move(name)), level_(level) {}

void Logger::vlog(LogLevel level, const char* fmt, va_list args) const {
  if (!enabled(level)) return;
  static constexpr const char* kTags[] = {"debug", "info", "warn", "error"};
  char line[2048];
  int n = format_log_time(line, sizeof line);
  if (n < 0 || static_cast<size_t>(n) >= sizeof line) return;
  const int prefix = std::snprintf(line + n, sizeof line - static_cast<size_t>(n),
                                   " [%s] %s: ", kTags[static_cast<int>(level)], name_.c_str());
  if (prefix < 0) return;
  n += prefix;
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
