#include "common/run_main.hpp"

#include <cstdio>
#include <exception>
#include <string>

#include "common/cli.hpp"
#include "common/config.hpp"

namespace tweezers::common {
namespace {

struct Failure {
  std::string what;
  int code;
};

// Called only inside a catch block: names the exception being handled and its code.
Failure current_failure(const ExitCodes& codes) {
  try {
    throw;
  } catch (const CliError& e) {
    return {e.what(), codes.usage};
  } catch (const ConfigError& e) {
    return {e.what(), codes.config};
  } catch (const std::exception& e) {
    return {e.what(), codes.failure};
  } catch (...) {
    return {"an exception that is not a std::exception", codes.failure};
  }
}

}  // namespace

int run_main(const Logger& log, ExitCodes codes, const std::function<int()>& body) {
  try {
    return body();
  } catch (...) {
    const Failure f = current_failure(codes);
    log.error("%s", f.what.c_str());
    return f.code;
  }
}

int run_main(std::string_view program, ExitCodes codes, const std::function<int()>& body) {
  try {
    return body();
  } catch (...) {
    const Failure f = current_failure(codes);
    std::fprintf(stderr, "%.*s: %s\n", static_cast<int>(program.size()), program.data(),
                 f.what.c_str());
    return f.code;
  }
}

}  // namespace tweezers::common
