#include "services/record/thread_priority.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace tweezers::record {

ThreadPriority parse_thread_priority(const std::string& text) {
  ThreadPriority p;
  if (text == "auto") return p;
  p.raise_when_behind = false;
  if (text == "idle") return p;
  if (text == "normal") {
    p.kind = ThreadPriority::Kind::kNormal;
    return p;
  }
  if (text.rfind("nice:", 0) == 0) {
    const std::string n = text.substr(5);
    std::size_t used = 0;
    int v = 0;
    try {
      v = std::stoi(n, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == n.size() && !n.empty() && v >= -20 && v <= 19) {
      p.kind = ThreadPriority::Kind::kNice;
      p.nice = v;
      return p;
    }
  }
  throw std::invalid_argument("'" + text + "' is not auto, idle, normal or nice:N (N in -20..19)");
}

std::string to_string(const ThreadPriority& p) {
  switch (p.kind) {
    case ThreadPriority::Kind::kIdle:
      return p.raise_when_behind ? "auto" : "idle";
    case ThreadPriority::Kind::kNice:
      return "nice:" + std::to_string(p.nice);
    case ThreadPriority::Kind::kNormal:
      break;
  }
  return "normal";
}

std::string apply_to_this_thread(const ThreadPriority& p) noexcept {
  switch (p.kind) {
    case ThreadPriority::Kind::kNormal: {
      sched_param sp{};
      sp.sched_priority = 0;
      const int rc = pthread_setschedparam(pthread_self(), SCHED_OTHER, &sp);
      if (rc != 0) return std::string("SCHED_OTHER: ") + std::strerror(rc);
      // Back to nice 0 may need CAP_SYS_NICE after a nice above it: not an error here.
      ::setpriority(PRIO_PROCESS, static_cast<id_t>(::gettid()), 0);
      return "";
    }
    case ThreadPriority::Kind::kIdle: {
      sched_param sp{};
      sp.sched_priority = 0;
      const int rc = pthread_setschedparam(pthread_self(), SCHED_IDLE, &sp);
      return rc == 0 ? "" : std::string("SCHED_IDLE: ") + std::strerror(rc);
    }
    case ThreadPriority::Kind::kNice: {
      // A thread's nice value is its own on Linux (setpriority on its tid).
      sched_param sp{};
      sp.sched_priority = 0;
      const int rc = pthread_setschedparam(pthread_self(), SCHED_OTHER, &sp);
      if (rc != 0) return std::string("SCHED_OTHER: ") + std::strerror(rc);
      if (::setpriority(PRIO_PROCESS, static_cast<id_t>(::gettid()), p.nice) != 0) {
        return "nice " + std::to_string(p.nice) + ": " + std::strerror(errno);
      }
      return "";
    }
  }
  return "";
}

}  // namespace tweezers::record
