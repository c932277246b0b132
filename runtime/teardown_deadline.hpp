#pragma once
// Bounds how long a tool's DDS teardown may take once its work is done.
//
// Fast DDS 2.9.1 can deadlock in a secured participant's teardown: a reader's destructor
// waits for the participant's timer thread, which waits on the security manager's lock,
// held by a discovery thread removing a peer that went away (docs/design/security-model.md).
// A node killed by its launcher after the grace period is one thing; the trial runner,
// whose result is already decided, would hang for good. TeardownDeadline is declared
// before the DDS entities and ArmTeardown after them: when the scope unwinds, ArmTeardown
// goes first and arms the deadline, the entities are destroyed, and TeardownDeadline's
// destructor disarms it. If the entities are not gone within the limit, the process
// exits with the code it was leaving with, and says why.
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include "common/log.hpp"

namespace tweezers::runtime {

class TeardownDeadline {
 public:
  TeardownDeadline(std::chrono::milliseconds limit, const common::Logger& log)
      : limit_(limit), log_(log) {}
  ~TeardownDeadline();
  TeardownDeadline(const TeardownDeadline&) = delete;
  TeardownDeadline& operator=(const TeardownDeadline&) = delete;

  // From now, the process exits with exit_code unless this is destroyed within the limit.
  void arm(int exit_code);

 private:
  const std::chrono::milliseconds limit_;
  const common::Logger& log_;
  std::mutex mutex_;
  std::condition_variable cv_;
  bool done_ = false;
  std::thread watch_;
};

// Arms its TeardownDeadline when it goes: with the code given to result(), or with
// failure_code while an exception unwinds the scope.
class ArmTeardown {
 public:
  ArmTeardown(TeardownDeadline& deadline, int failure_code)
      : deadline_(deadline),
        code_(failure_code),
        failure_(failure_code),
        exceptions_(std::uncaught_exceptions()) {}
  ~ArmTeardown() { deadline_.arm(std::uncaught_exceptions() > exceptions_ ? failure_ : code_); }
  ArmTeardown(const ArmTeardown&) = delete;
  ArmTeardown& operator=(const ArmTeardown&) = delete;
  void result(int code) noexcept { code_ = code; }

 private:
  TeardownDeadline& deadline_;
  int code_;
  const int failure_;
  const int exceptions_;
};

}  // namespace tweezers::runtime
