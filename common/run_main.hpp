#pragma once
// The one try/catch of every executable's main(): the body runs, and an exception that
// escapes it becomes one error line and the exit code for its kind, never a crash. The
// command line is parsed before (Cli::parse returns its own codes: 0 for --help, 2 for a
// usage error), so the body sees only errors found after parsing.
#include <functional>
#include <string_view>

#include "common/log.hpp"

namespace tweezers::common {

// The exit code for each kind of error: a CliError is a usage error found after parsing (a
// bad value, options that do not go together), a ConfigError a configuration file that is
// not valid, anything else a failure at run time.
struct ExitCodes {
  int usage = 2;
  int config = 1;
  int failure = 1;
};

// Returns body's exit code, or the code for what it threw, logged through log.
int run_main(const Logger& log, ExitCodes codes, const std::function<int()>& body);
inline int run_main(const Logger& log, const std::function<int()>& body) {
  return run_main(log, ExitCodes{}, body);
}

// The same for a tool without a Logger: the error line is "program: what" on stderr.
int run_main(std::string_view program, ExitCodes codes, const std::function<int()>& body);
inline int run_main(std::string_view program, const std::function<int()>& body) {
  return run_main(program, ExitCodes{}, body);
}

}  // namespace tweezers::common
