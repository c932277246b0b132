// The dashboard in a real browser against a running sim pipeline (tweezers-launch
// config/launch/sim.yaml, real time, trials driven by tweezers-trials --attach): two
// headless Chromiums (DevTools protocol, devtools.hpp) load the page at once while the
// test scrapes /metrics; the figures must change over a few seconds, no script error may
// be logged, and a screenshot is kept in the build tree (DASHBOARD_ARTIFACT_DIR).
#include <gtest/gtest.h>
#include <httplib.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <tuple>

#include "../pipeline/launch_log.hpp"
#include "browser.hpp"
#include "common/child_process.hpp"
#include "devtools.hpp"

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

// Up: path answers 200 before end.
bool wait_for_ok(httplib::Client& http, const char* path,
                 std::chrono::steady_clock::time_point end) {
  bool up = false;
  while (!up && std::chrono::steady_clock::now() < end) {
    auto r = http.Get(path);
    up = r && r->status == 200;
    if (!up) std::this_thread::sleep_for(250ms);
  }
  return up;
}

// One browser's page, first and a few seconds later: the figures moved on, no script
// error, the camera view as asked for (with_camera: ?camera=1).
void check_page(const std::string& first, const std::string& later, bool with_camera,
                tweezers::test::DevTools& browser) {
  ASSERT_NE(later.find("id=\"selfcheck\""), std::string::npos) << later.substr(0, 2000);
  const PageCheck c1 = check_of(first), c2 = check_of(later);
  EXPECT_GE(c1.reports, 2) << first.substr(0, 2000);
  EXPECT_GT(c2.reports, c1.reports);
  EXPECT_GT(c2.last_uptime, c1.last_uptime + 2.0);
  EXPECT_NE(c2.samples, c1.samples);
  if (with_camera) {
    EXPECT_GT(c2.camera, c1.camera) << "the camera view did not refresh";
  } else {
    EXPECT_EQ(c2.camera, 0) << "the camera view is off by default, yet pictures came";
    EXPECT_EQ(dom_text(later, "camera-info"), "off");
  }
  EXPECT_EQ(c2.errors, 0) << dom_text(later, "script-errors");
  EXPECT_EQ(browser.script_errors(), "");
  EXPECT_NE(later.find(">camera/frame<"), std::string::npos);
  // Misses come with their causes, and the figure of real lateness with the timer floor
  // it is checked against.
  EXPECT_EQ(later.find("not attributed"), std::string::npos);
  EXPECT_NE(dom_text(later, "timer-floor"), "–") << "no timer floor on the page";
  EXPECT_NE(dom_text(later, "misses-real"), "");
  EXPECT_NE(dom_text(later, "strategy"), "–") << "no servo/status on the page";
}

// The screenshot kept in the build tree, and the live /metrics text through promtool.
void check_screenshot_and_metrics(tweezers::test::DevTools& a, const fs::path& dir) {
  const fs::path artifacts = DASHBOARD_ARTIFACT_DIR;
  fs::create_directories(artifacts);
  const fs::path shot = artifacts / "dashboard.png";
  fs::remove(shot);
  a.screenshot(shot);
  ASSERT_TRUE(fs::exists(shot));
  EXPECT_GT(fs::file_size(shot), 20000u);
  std::printf("screenshot: %s\n", shot.c_str());

  if (std::system("command -v promtool > /dev/null 2>&1") == 0) {
    const std::string cmd = "promtool check metrics < " + (dir / "metrics.prom").string();
    EXPECT_EQ(std::system(cmd.c_str()), 0) << "the live /metrics text fails promtool";
  } else {
    std::printf("promtool missing: the live /metrics text was not linted\n");
  }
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
  struct Cleanup {
    fs::path dir;
    ~Cleanup() { fs::remove_all(dir); }
  } cleanup{dir};  // first made, last gone: after the browsers and the pipeline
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
  ASSERT_TRUE(wait_for_ok(http, "/metrics", end)) << "no monitor:\n"
                                                  << tweezers::test::slurp(launch.path());
  Trials trials(domain, dir);
  ASSERT_TRUE(wait_for_ok(http, "/camera.jpg", end))
      << "no camera view from the monitor:\n"
      << tweezers::test::slurp(launch.path()) << tweezers::test::slurp(dir / "trials.log");
  std::this_thread::sleep_for(2s);  // a trial under way

  const std::string url = "http://127.0.0.1:" + std::to_string(port) + "/";
  // Two browsers at once, and a scrape while they hold their event streams.
  // One with the camera view asked for, one as a page opens by default: without it.
  tweezers::test::DevTools a(chromium, dir / "profile-a", dir / "a.log", url + "?camera=1", 1600,
                             1300);
  tweezers::test::DevTools b(chromium, dir / "profile-b", dir / "b.log", url, 1600, 1300);
  const auto run_both = [&](std::chrono::milliseconds how_long) {
    for (auto t = 0ms; t < how_long; t += 200ms) {
      a.pump(100ms);
      b.pump(100ms);
    }
  };
  // Until both pages show two reports: on a loaded machine a page can take a while to
  // load (the monitor's HTTP threads run at nice 19), which is not what this checks.
  const auto loaded_by = std::chrono::steady_clock::now() + 40s;
  run_both(6s);
  while (std::chrono::steady_clock::now() < loaded_by &&
         (check_of(a.dom()).reports < 2 || check_of(b.dom()).reports < 2)) {
    run_both(1s);
  }
  const std::string a1 = a.dom(), b1 = b.dom();
  const auto scrape = http.Get("/metrics");
  ASSERT_TRUE(scrape);
  EXPECT_EQ(scrape->status, 200);
  EXPECT_NE(scrape->body.find("tweezers_stage_latency_seconds_bucket{stage=\"end_to_end\""),
            std::string::npos);
  std::ofstream(dir / "metrics.prom") << scrape->body;
  run_both(4s);  // a few seconds later: the figures moved on
  const std::string a2 = a.dom(), b2 = b.dom();

  ASSERT_NO_FATAL_FAILURE(check_page(a1, a2, true, a));
  ASSERT_NO_FATAL_FAILURE(check_page(b1, b2, false, b));

  check_screenshot_and_metrics(a, dir);
}
