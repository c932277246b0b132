// The dashboard in a real browser against a running sim pipeline (tweezers-launch
// config/launch/sim.yaml, real time, trials driven by tweezers-trials --attach): two
// headless Chromiums load the page at once while the test scrapes /metrics; the figures
// must change over a few seconds, no script error may be logged, and a screenshot is
// kept in the build tree (DASHBOARD_ARTIFACT_DIR).
#include <gtest/gtest.h>
#include <httplib.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <future>
#include <string>
#include <thread>

#include "../pipeline/launch_log.hpp"
#include "browser.hpp"
#include "common/child_process.hpp"

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using tweezers::test::dom_attribute;
using tweezers::test::dom_text;

namespace {

class Trials {
 public:
  explicit Trials(int domain, const fs::path& dir) {
    const std::vector<std::string> args = {bin_path("tweezers-trials"),
                                           "--attach",
                                           "--realtime",
                                           "--json",
                                           "--scenario",
                                           "plane_slide",
                                           "--trials",
                                           "50",
                                           "--seed",
                                           "5",
                                           "--trial-timeout",
                                           "10",
                                           "--domain",
                                           std::to_string(domain),
                                           "--out",
                                           (dir / "trials").string(),
                                           "--qos",
                                           source_path("config/qos/tweezers.xml")};
    const std::string log = (dir / "trials.log").string();
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    pid_ = tweezers::common::spawn_process(args, {.stdout_fd = fd, .stderr_fd = fd});
    ::close(fd);
  }
  ~Trials() {
    kill(pid_, SIGTERM);
    waitpid(pid_, nullptr, 0);
  }
  Trials(const Trials&) = delete;
  Trials& operator=(const Trials&) = delete;

 private:
  pid_t pid_ = -1;
};

double number_or(const std::string& s, double fallback) {
  try {
    return s.empty() ? fallback : std::stod(s);
  } catch (const std::exception&) {
    return fallback;
  }
}

// What one page load showed, from the page's own record (index.html's #selfcheck).
struct PageCheck {
  int reports = 0, camera = 0, errors = -1;
  double first_uptime = -1, last_uptime = -1;
  std::string samples;
};

PageCheck check_of(const std::string& dom) {
  PageCheck c;
  c.reports = static_cast<int>(number_or(dom_attribute(dom, "selfcheck", "data-reports"), 0));
  c.camera = static_cast<int>(number_or(dom_attribute(dom, "selfcheck", "data-camera"), 0));
  c.errors = static_cast<int>(number_or(dom_attribute(dom, "selfcheck", "data-errors"), -1));
  c.first_uptime = number_or(dom_attribute(dom, "selfcheck", "data-first-uptime"), -1);
  c.last_uptime = number_or(dom_attribute(dom, "selfcheck", "data-last-uptime"), -1);
  c.samples = dom_attribute(dom, "selfcheck", "data-samples");
  return c;
}

// Console lines Chromium logs for a script error on the page.
std::string script_errors_in(const std::string& log) {
  std::string found;
  std::istringstream in(log);
  std::string line;
  while (std::getline(in, line)) {
    if (line.find("CONSOLE") != std::string::npos &&
        (line.find("Uncaught") != std::string::npos || line.find("Error") != std::string::npos)) {
      found += line + "\n";
    }
  }
  return found;
}

}  // namespace

TEST(DashboardBrowser, ShowsTheLivePipelineInTwoBrowsersWithoutScriptErrors) {
  const std::string chromium = tweezers::test::find_chromium();
  if (chromium.empty()) {
    GTEST_SKIP() << "needs headless Chromium (Debian package chromium; scripts/setup.sh "
                    "installs it)";
  }
  const int domain = test_domain();
  const int port = 21000 + domain;
  const fs::path dir = fs::path(::testing::TempDir()) / ("dashboard_" + std::to_string(getpid()));
  fs::create_directories(dir);
  LaunchLog launch(realtime_pipeline_args(domain, (dir / "monitor.jsonl").string(),
                                          {"--set", "monitor.arg=--http-port", "--set",
                                           "monitor.arg=" + std::to_string(port)}),
                   (dir / "launch.log").string());
  ASSERT_TRUE(launch.started());

  httplib::Client http("127.0.0.1", port);
  http.set_connection_timeout(1, 0);
  http.set_read_timeout(5, 0);
  // Up, then trials under way (the sim renders frames in a trial), and frames flowing
  // into the camera view (a request for it is what starts the copies).
  const auto end = std::chrono::steady_clock::now() + 60s;
  bool up = false;
  while (!up && std::chrono::steady_clock::now() < end) {
    auto r = http.Get("/metrics");
    up = r && r->status == 200;
    if (!up) std::this_thread::sleep_for(250ms);
  }
  ASSERT_TRUE(up) << "no monitor:\n" << tweezers::test::slurp(launch.path());
  Trials trials(domain, dir);
  bool camera = false;
  while (!camera && std::chrono::steady_clock::now() < end) {
    auto r = http.Get("/camera.jpg");
    camera = r && r->status == 200;
    if (!camera) std::this_thread::sleep_for(250ms);
  }
  ASSERT_TRUE(camera) << "no camera view from the monitor:\n"
                      << tweezers::test::slurp(launch.path())
                      << tweezers::test::slurp(dir / "trials.log");
  std::this_thread::sleep_for(2s);  // a trial under way

  const std::string url = "http://127.0.0.1:" + std::to_string(port) + "/";
  // Two browsers at once, and a scrape while they hold their event streams.
  auto second = std::async(std::launch::async, [&] {
    return tweezers::test::run_chromium(chromium, url, dir, "second", 15000, {"--dump-dom"});
  });
  const auto first =
      tweezers::test::run_chromium(chromium, url, dir, "first", 15000, {"--dump-dom"});
  const auto scrape = http.Get("/metrics");
  const auto other = second.get();
  ASSERT_TRUE(scrape);
  EXPECT_EQ(scrape->status, 200);
  EXPECT_NE(scrape->body.find("tweezers_stage_latency_seconds_bucket{stage=\"end_to_end\""),
            std::string::npos);
  std::ofstream(dir / "metrics.prom") << scrape->body;

  for (const auto* run : {&first, &other}) {
    ASSERT_NE(run->out.find("id=\"selfcheck\""), std::string::npos)
        << "no page: exit " << run->exit_code << "\n"
        << run->err.substr(0, 4000);
    const PageCheck c = check_of(run->out);
    // Within one page load the figures moved: several reports, a later uptime.
    EXPECT_GE(c.reports, 3) << run->out.substr(0, 2000);
    EXPECT_GT(c.last_uptime, c.first_uptime);
    EXPECT_GE(c.camera, 3) << "the camera view did not refresh";
    EXPECT_EQ(c.errors, 0) << dom_text(run->out, "script-errors");
    EXPECT_EQ(script_errors_in(run->err), "");
    EXPECT_NE(run->out.find(">camera/frame<"), std::string::npos);
    EXPECT_NE(run->out.find("not attributed"), std::string::npos);
  }

  // A second look a few seconds later: the pipeline's figures went on.
  std::this_thread::sleep_for(2s);
  const fs::path artifacts = DASHBOARD_ARTIFACT_DIR;
  fs::create_directories(artifacts);
  const fs::path shot = artifacts / "dashboard.png";
  fs::remove(shot);
  const auto later =
      tweezers::test::run_chromium(chromium, url, dir, "later", 15000,
                                   {"--dump-dom", "--hide-scrollbars", "--window-size=1600,1300",
                                    "--screenshot=" + shot.string()});
  const PageCheck a = check_of(first.out), b = check_of(later.out);
  EXPECT_GT(b.last_uptime, a.last_uptime + 2.0);
  EXPECT_NE(b.samples, a.samples);
  EXPECT_EQ(b.errors, 0);
  EXPECT_EQ(script_errors_in(later.err), "");
  EXPECT_NE(dom_text(later.out, "strategy"), "–") << "no servo/status on the page";
  ASSERT_TRUE(fs::exists(shot)) << later.err.substr(0, 4000);
  EXPECT_GT(fs::file_size(shot), 20000u);
  std::printf("screenshot: %s\n", shot.c_str());

  if (std::system("command -v promtool > /dev/null 2>&1") == 0) {
    const std::string cmd = "promtool check metrics < " + (dir / "metrics.prom").string();
    EXPECT_EQ(std::system(cmd.c_str()), 0) << "the live /metrics text fails promtool";
  } else {
    std::printf("promtool missing: the live /metrics text was not linted\n");
  }
  fs::remove_all(dir);
}
