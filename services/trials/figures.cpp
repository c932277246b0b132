#include "services/trials/figures.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/child_process.hpp"
#include "services/trials/plot.hpp"

namespace tweezers::trials {

namespace fs = std::filesystem;

namespace {

void write_trajectory(const std::string& path, const Trajectory& tr) {
  std::ofstream f(path);
  f.precision(17);  // the data behind a figure: no digits lost
  f << "t,true_target_u,true_target_v,visible,true_tip_u,true_tip_v,target_x,target_z,tip_x,"
       "tip_z,tip_on_table,outcome\n";
  const auto num = [&f](double v) -> std::ofstream& {
    if (v == v) f << v;  // NaN (target out of view) stays empty
    return f;
  };
  for (std::size_t i = 0; i < tr.t.size(); ++i) {
    num(tr.t[i]) << ',';
    num(tr.target_u[i]) << ',';
    num(tr.target_v[i]) << ',' << tr.visible[i] << ',';
    num(tr.tip_u[i]) << ',';
    num(tr.tip_v[i]) << ',';
    num(tr.target_x[i]) << ',';
    num(tr.target_z[i]) << ',';
    num(tr.tip_x[i]) << ',';
    num(tr.tip_z[i]) << ',' << tr.on_table[i] << ',' << tr.outcome[i] << '\n';
  }
  if (!f) throw std::runtime_error("cannot write " + path);
}

// The previous plain previews, where matplotlib cannot draw the figures.
std::vector<std::string> opencv_previews(
    const std::string& dir, const std::vector<std::pair<std::string, Trajectory>>& shown,
    const std::vector<double>& latency_us) {
  std::vector<std::string> written;
  for (const auto& [scenario, tr] : shown) {
    if (tr.t.empty()) continue;
    std::vector<double> t_ms, tx_mm, tz_mm, px_mm, pz_mm;
    for (std::size_t i = 0; i < tr.t.size(); ++i) {
      t_ms.push_back((tr.t[i] - tr.t.front()) * 1e3);
      tx_mm.push_back(tr.target_x[i] * 1e3);
      tz_mm.push_back(tr.target_z[i] * 1e3);
      px_mm.push_back(tr.tip_x[i] * 1e3);
      pz_mm.push_back(tr.tip_z[i] * 1e3);
    }
    const std::string image = dir + "/" + scenario + "_image_plane.png";
    write_line_plot(image,
                    {.title = scenario + ": target and tweezers tip in the image plane",
                     .x_label = "u [px]",
                     .y_label = "v [px]",
                     .invert_y = true,
                     .equal_aspect = true},
                    {{"target", tr.target_u, tr.target_v, 0xd62728, false},
                     {"tweezers tip", tr.tip_u, tr.tip_v, 0x1f77b4, false}});
    written.push_back(image);
    const std::string time = dir + "/" + scenario + "_vs_time.png";
    write_line_plot(time,
                    {.title = scenario + ": target and tip against time",
                     .x_label = "t [ms]",
                     .y_label = "position [mm]"},
                    {{"target x", t_ms, tx_mm, 0xd62728, false},
                     {"tip x", t_ms, px_mm, 0x1f77b4, false},
                     {"target z", t_ms, tz_mm, 0xff7f0e, true},
                     {"tip z", t_ms, pz_mm, 0x2ca02c, true}});
    written.push_back(time);
  }
  if (!latency_us.empty()) {
    const std::string hist = dir + "/latency_histogram.png";
    write_histogram(hist,
                    {.title = "end-to-end latency: exposure to command applied",
                     .x_label = "latency [us]",
                     .y_label = "count"},
                    latency_us, 40);
    written.push_back(hist);
  }
  return written;
}

// Runs argv with stdout into out_path; returns the exit status (127: not found).
int run_to_file(const std::vector<std::string>& argv, const std::string& out_path) {
  const int fd = ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return -1;
  pid_t pid = -1;
  try {
    pid = common::spawn_process(argv, {.stdout_fd = fd, .stdin_null = true});
  } catch (const std::exception&) {
    ::close(fd);
    return 127;
  }
  ::close(fd);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

std::vector<std::string> write_figure_data(
    const std::string& dir, const std::vector<std::pair<std::string, Trajectory>>& shown,
    const std::vector<double>& latency_us) {
  std::vector<std::string> written;
  for (const auto& [scenario, tr] : shown) {
    if (tr.t.empty()) continue;
    const std::string path = dir + "/" + scenario + "_trajectory.csv";
    write_trajectory(path, tr);
    written.push_back(path);
  }
  if (!latency_us.empty()) {
    const std::string path = dir + "/latency_us.csv";
    std::ofstream f(path);
    f.precision(17);
    f << "e2e_us\n";
    for (double v : latency_us) f << v << '\n';
    if (!f) throw std::runtime_error("cannot write " + path);
    written.push_back(path);
  }
  return written;
}

std::string plot_script_path(const std::string& bin_dir) {
  std::error_code ec;
  if (const char* env = std::getenv("TWEEZERS_PLOT_SCRIPT"); env && *env) return env;
#ifdef TWEEZERS_SOURCE_PLOT_SCRIPT
  if (fs::is_regular_file(TWEEZERS_SOURCE_PLOT_SCRIPT, ec)) return TWEEZERS_SOURCE_PLOT_SCRIPT;
#endif
  const fs::path installed = fs::path(bin_dir) / ".." / "share" / "tweezers" / "plot_trials.py";
  if (fs::is_regular_file(installed, ec)) return installed.lexically_normal().string();
  return "";
}

std::vector<std::string> write_figures(const std::string& dir, const std::string& script,
                                       const std::vector<std::pair<std::string, Trajectory>>& shown,
                                       const std::vector<double>& latency_us,
                                       const common::Logger& log) {
  std::string why;
  std::error_code ec;
  if (script.empty()) {
    why = "scripts/plot_trials.py not found (set $TWEEZERS_PLOT_SCRIPT)";
  } else {
    const std::string listing = dir + "/.figures";
    // Debian's python3 first: python3-matplotlib is installed for it, while a python3
    // earlier on $PATH (a virtualenv, pyenv) may lack it.
    const bool debian_python = fs::is_regular_file("/usr/bin/python3", ec);
    const int rc = run_to_file(
        debian_python ? std::vector<std::string>{"/usr/bin/python3", script, dir}
                      : std::vector<std::string>{"/usr/bin/env", "python3", script, dir},
        listing);
    std::ifstream in(listing);
    std::vector<std::string> figures;
    for (std::string line; std::getline(in, line);) {
      if (!line.empty()) figures.push_back(line);
    }
    fs::remove(listing, ec);
    if (rc == 0) return figures;
    why = rc == 127 ? "python3 is missing (apt-get install python3 python3-matplotlib)"
                    : script + " failed with status " + std::to_string(rc) +
                          " (python3-matplotlib installed? its message is above)";
  }
  log.warn("figures: %s; drawing plain PNG previews instead", why.c_str());
  return opencv_previews(dir, shown, latency_us);
}

}  // namespace tweezers::trials
