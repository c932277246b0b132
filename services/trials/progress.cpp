#include "services/trials/progress.hpp"

#include <algorithm>
#include <cmath>

namespace tweezers::trials {

namespace {

// Plain lines (not a terminal): one every this many trials, or this many seconds.
constexpr std::size_t kPlainEveryTrials = 10;
constexpr double kPlainEverySeconds = 10.0;

}  // namespace

double progress_fraction(const ProgressPlan& plan, const ProgressSnapshot& s) {
  double f = 0.0;
  if (plan.duration_s > 0.0) {
    f = s.elapsed_s / plan.duration_s;
  } else if (plan.total_trials > 0) {
    f = static_cast<double>(s.done) / static_cast<double>(plan.total_trials);
  } else {
    f = 1.0;
  }
  if (!std::isfinite(f)) return 0.0;
  return std::clamp(f, 0.0, 1.0);
}

double progress_eta_s(const ProgressPlan& plan, const ProgressSnapshot& s) {
  if (plan.duration_s > 0.0) return std::max(0.0, plan.duration_s - s.elapsed_s);
  if (s.done == 0 || !(s.elapsed_s >= 0.0)) return -1.0;
  if (s.done >= plan.total_trials) return 0.0;
  const double per_trial = s.elapsed_s / static_cast<double>(s.done);
  return per_trial * static_cast<double>(plan.total_trials - s.done);
}

std::string format_duration(double seconds) {
  if (!(seconds >= 0.0) || !std::isfinite(seconds)) return "?";
  const auto total = static_cast<long long>(std::llround(seconds));
  char buf[32];
  if (total >= 3600) {
    std::snprintf(buf, sizeof buf, "%lldh%02lldm", total / 3600, (total / 60) % 60);
  } else if (total >= 60) {
    std::snprintf(buf, sizeof buf, "%lldm%02llds", total / 60, total % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%llds", total);
  }
  return buf;
}

std::string format_progress(const ProgressPlan& plan, const ProgressSnapshot& s, int bar_width) {
  std::string out;
  if (bar_width > 0) {
    const double f = progress_fraction(plan, s);
    const int filled = std::clamp(static_cast<int>(f * bar_width), 0, bar_width);
    out += '[';
    out.append(static_cast<std::size_t>(filled), '#');
    out.append(static_cast<std::size_t>(bar_width - filled), '.');
    out += "] ";
  }
  char buf[160];
  if (plan.duration_s > 0.0) {
    std::snprintf(buf, sizeof buf, "%s/%s, %zu trials", format_duration(s.elapsed_s).c_str(),
                  format_duration(plan.duration_s).c_str(), s.done);
  } else {
    std::snprintf(buf, sizeof buf, "%zu/%zu trials", s.done, plan.total_trials);
  }
  out += buf;
  if (s.done > 0) {
    std::snprintf(buf, sizeof buf, ", %.0f%% grasped",
                  100.0 * static_cast<double>(s.grasped) / static_cast<double>(s.done));
    out += buf;
  }
  out += ", ETA " + format_duration(progress_eta_s(plan, s));
  if (!s.what.empty()) out += " (" + s.what + ")";
  return out;
}

Progress::Progress(ProgressPlan plan, bool tty, std::FILE* out)
    : plan_(plan), tty_(tty), out_(out) {}

void Progress::update(const ProgressSnapshot& s) {
  if (tty_) {
    // Erase to the end of the line: a shorter line must not leave the last one's tail.
    std::fprintf(out_, "\r%s\033[K", format_progress(plan_, s, 30).c_str());
    std::fflush(out_);
    return;
  }
  if (s.done % kPlainEveryTrials == 0 || s.elapsed_s - last_plain_s_ >= kPlainEverySeconds) {
    last_plain_s_ = s.elapsed_s;
    std::fprintf(out_, "trials: %s\n", format_progress(plan_, s, 0).c_str());
  }
}

void Progress::finish(const ProgressSnapshot& s) {
  if (finished_) return;
  finished_ = true;
  if (tty_) {
    std::fprintf(out_, "\r%s\033[K\n", format_progress(plan_, s, 30).c_str());
  } else {
    std::fprintf(out_, "trials: %s\n", format_progress(plan_, s, 0).c_str());
  }
  std::fflush(out_);
}

}  // namespace tweezers::trials
