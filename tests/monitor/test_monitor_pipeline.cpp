// tweezers-monitor against a real publisher process: features and joint states at
// 500 Hz with known stamps, a 200 ms pause, then 500 Hz again. The monitor must count
// the pause's deadline misses (DDS and its own arrival gaps), report the stage
// latencies the stamps encode, show the publisher's diagnostics, and serve /metrics.
#include <arpa/inet.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

extern char** environ;
namespace fs = std::filesystem;

namespace {

std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

pid_t spawn(const std::vector<std::string>& args, const fs::path& out, const fs::path& err) {
  std::vector<std::string> copy = args;
  std::vector<char*> argv;
  for (auto& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -1;
}

// Exit code, or -1 if it did not end within the timeout.
int wait_exit(pid_t pid, std::chrono::seconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return -1;
}

std::string http_get(int port, const std::string& path) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  inet_pton(AF_INET, "127.0.0.1", &addr.sin_addr);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    ::close(fd);
    return "";
  }
  const std::string req = "GET " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
  ::send(fd, req.data(), req.size(), 0);
  std::string out;
  char buf[8192];
  ssize_t n = 0;
  while ((n = ::recv(fd, buf, sizeof buf, 0)) > 0) out.append(buf, static_cast<std::size_t>(n));
  ::close(fd);
  return out;
}

// The flat JSON object of one topic or stage inside a report line.
std::string object_with(const std::string& json, const std::string& key_value) {
  const auto at = json.find(key_value);
  if (at == std::string::npos) return "";
  const auto begin = json.rfind('{', at);
  return json.substr(begin, json.find('}', at) - begin + 1);
}

double number(const std::string& object, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(object, m, std::regex("\"" + key + "\":(-?[0-9.eE+-]+)"))) return -1.0;
  return std::stod(m[1]);
}

// /metrics and the dashboard on the monitor's port; returns the metrics text.
std::string check_metrics_and_pages(int port, const fs::path& dir) {
  const std::string metrics = http_get(port, "/metrics");
  EXPECT_EQ(metrics.rfind("HTTP/1.1 200 OK", 0), 0u)
      << metrics.substr(0, 200) << read_file(dir / "monitor.err");
  for (const char* name :
       {"# TYPE tweezers_topic_deadline_missed_total counter",
        "tweezers_topic_samples_total{topic=\"vision/features\"}",
        "tweezers_topic_rate_hz{topic=\"hand/joint_state\"}",
        "tweezers_topic_liveliness_changes_total{topic=\"vision/features\"}",
        "tweezers_topic_samples_lost_total{topic=\"camera/frame\"}",
        "# TYPE tweezers_stage_latency_seconds histogram",
        "tweezers_stage_latency_seconds_bucket{stage=\"end_to_end\",le=\"0.001\"}",
        "tweezers_deadline_misses_total{topic=\"vision/features\",reader=\"monitor\","
        "cause=\"delivery_late\"}",
        "tweezers_node_loop_overruns_total{node=\"test-publisher\"}"}) {
    EXPECT_NE(metrics.find(name), std::string::npos) << name;
  }
  // The same port serves the dashboard, and answers what it does not have with 404.
  const std::string page = http_get(port, "/");
  EXPECT_EQ(page.rfind("HTTP/1.1 200 OK", 0), 0u) << page.substr(0, 200);
  EXPECT_NE(page.find("<title>tweezers"), std::string::npos);
  EXPECT_EQ(http_get(port, "/nothing").rfind("HTTP/1.1 404", 0), 0u);
  return metrics;
}

// The summary's counts of vision/features and hand/joint_state across the pause.
void check_topic_counts(const std::string& summary, double first_burst, double sent) {
  const std::string features = object_with(summary, "\"topic\":\"vision/features\"");
  ASSERT_FALSE(features.empty()) << summary;
  // Everything before the pause and more after it; never more than was sent.
  EXPECT_GE(number(features, "samples"), first_burst + 50.0) << features;
  EXPECT_LE(number(features, "samples"), sent) << features;
  EXPECT_DOUBLE_EQ(number(features, "deadline_ms"), 4.0);
  // A 200 ms pause is 50 deadline periods of 4 ms: DDS and the arrival gaps see them
  // (more only if this loaded machine stalls the publisher as well).
  // Fast DDS re-arms its deadline timer from when the timer thread ran, so on a loaded
  // machine it under-counts a long silence (hence only half the periods asserted); the
  // monitor's own count from arrival times is the exact one.
  EXPECT_GE(number(features, "deadline_missed"), 25.0) << features;
  EXPECT_LE(number(features, "deadline_missed"), 400.0) << features;
  EXPECT_GE(number(features, "gap_missed"), 48.0) << features;
  EXPECT_LE(number(features, "gap_missed"), 400.0) << features;
  EXPECT_GE(number(features, "max_gap_ms"), 195.0) << features;
  // The writer came alive and still is.
  EXPECT_GE(number(features, "liveliness_changes"), 1.0) << features;
  EXPECT_EQ(number(features, "alive_writers"), 1.0) << features;
  EXPECT_LT(number(features, "max_gap_ms"), 1000.0) << features;
  EXPECT_EQ(number(features, "malformed"), 0.0) << features;
  const std::string state = object_with(summary, "\"topic\":\"hand/joint_state\"");
  EXPECT_GE(number(state, "deadline_missed"), 25.0) << state;
  EXPECT_GE(number(state, "gap_missed"), 48.0) << state;
}

void check_stage_latencies(const std::string& summary, double first_burst) {
  // Stage latencies are those the publisher wrote into the stamps (1/64 resolution).
  const auto total_p50 = [&](const std::string& stage) {
    const auto at = summary.find("\"stage\":\"" + stage + "\"");
    const std::string rest = summary.substr(at, summary.find("\"stage\"", at + 8) - at);
    const std::string total = rest.substr(rest.find("\"total\""));
    return std::pair{number(total, "p50_us"), number(total, "count")};
  };
  const auto [f2f, f2f_n] = total_p50("frame_to_features");
  EXPECT_NEAR(f2f, 200.0, 200.0 / 64 + 0.01);
  EXPECT_GE(f2f_n, first_burst);
  const auto [e2e, e2e_n] = total_p50("end_to_end");
  EXPECT_NEAR(e2e, 800.0, 800.0 / 64 + 0.01);
  EXPECT_GE(e2e_n, first_burst);
  const auto [c2a, c2a_n] = total_p50("command_to_applied");
  EXPECT_NEAR(c2a, 100.0, 100.0 / 64 + 0.01);
  // Frames came by loan (1.3 MB each, never copied by the monitor).
  const auto [e2f, e2f_n] = total_p50("exposure_to_frame");
  EXPECT_NEAR(e2f, 100.0, 100.0 / 64 + 0.01);
  EXPECT_GE(e2f_n, first_burst * 0.9);
  const std::string frame = object_with(summary, "\"topic\":\"camera/frame\"");
  EXPECT_GE(number(frame, "gap_missed"), 48.0) << frame;
  // Nothing published commands: that stage stays empty rather than invented.
  EXPECT_EQ(total_p50("features_to_command").second, 0.0);
}

void check_misses_attributed(const std::string& summary, const std::string& metrics) {
  // Every miss attributed from the stamps: in the pause the writer's stamps stop, so at
  // least the 48 periods above are the writer's; the causes add up to the arrival-gap
  // count, and none is left unexplained (every sample is stamped, on one clock).
  const auto report = nlohmann::json::parse(summary.substr(summary.rfind("{\"stamp_ns\"")));
  const auto& misses = report.at("misses");
  EXPECT_GE(misses.at("timer_floor_us").get<double>(), 0.0);
  for (const auto& t : misses.at("topics")) {
    const std::string topic = t.at("topic").get<std::string>();
    const auto& periods = t.at("periods");
    std::uint64_t sum = 0;
    for (const auto& [cause, n] : periods.items()) sum += n.get<std::uint64_t>();
    const std::string gaps = object_with(summary, "\"topic\":\"" + topic + "\"");
    EXPECT_EQ(static_cast<double>(sum), number(gaps, "gap_missed")) << topic << " " << t.dump();
    EXPECT_EQ(periods.at("unexplained").get<int>(), 0) << topic << " " << t.dump();
    if (topic == "vision/features" || topic == "hand/joint_state" || topic == "camera/frame") {
      EXPECT_GE(periods.at("writer_late").get<int>(), 48) << topic << " " << t.dump();
    }
    std::printf("misses by cause at the monitor, %s: %s\n", topic.c_str(), periods.dump().c_str());
  }
  // The pause is the longest miss on vision/features, and the writer's.
  for (const auto& t : misses.at("topics")) {
    if (t.at("topic") != "vision/features") continue;
    const auto& longest = t.at("longest");
    ASSERT_TRUE(longest.is_object()) << t.dump();
    EXPECT_GE(longest.at("gap_ms").get<double>(), 195.0) << longest.dump();
    EXPECT_EQ(longest.at("cause").get<std::string>(), "writer_late") << longest.dump();
  }
  // The same in /metrics, per topic, reader and cause.
  EXPECT_NE(metrics.find("tweezers_deadline_misses_total{topic=\"vision/features\","
                         "reader=\"monitor\",cause=\"writer_late\"}"),
            std::string::npos);
}

class MonitorPipeline : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* bin = std::getenv("TWEEZERS_BIN_DIR");
    const char* domain = std::getenv("TWEEZERS_TEST_DOMAIN");
    ASSERT_TRUE(bin && domain) << "run through ctest (TWEEZERS_BIN_DIR, TWEEZERS_TEST_DOMAIN)";
    monitor_ = (fs::path(bin) / "tweezers-monitor").string();
    domain_ = domain;
    dir_ = fs::temp_directory_path() / ("monitor_it_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    for (pid_t p : {monitor_pid_, publisher_pid_}) {
      if (p > 0) {
        kill(p, SIGKILL);
        waitpid(p, nullptr, 0);
      }
    }
    fs::remove_all(dir_);
    [[maybe_unused]] const int rc = std::system("fastdds shm clean > /dev/null 2>&1");
  }
  std::string monitor_, domain_;
  fs::path dir_;
  pid_t monitor_pid_ = -1, publisher_pid_ = -1;
};

TEST_F(MonitorPipeline, CountsThePauseAndReportsLatencies) {
  std::ofstream(dir_ / "monitor.yaml") << "camera_rate_hz: 500\nstate_rate_hz: 500\n"
                                          "deadline_factor: 2\nreport_period_s: 0.5\n";
  const int port = 20000 + std::atoi(domain_.c_str());
  monitor_pid_ = spawn(
      {monitor_, "--config", (dir_ / "monitor.yaml").string(), "--domain", domain_, "--json-out",
       (dir_ / "report.jsonl").string(), "--metrics-port", std::to_string(port), "--json"},
      dir_ / "monitor.out", dir_ / "monitor.err");
  ASSERT_GT(monitor_pid_, 0);
  publisher_pid_ = spawn({MONITOR_TEST_PUBLISHER, "--domain", domain_, "--rate", "500", "--run-s",
                          "1", "--pause-ms", "200", "--deadline-ms", "4", "--frames"},
                         dir_ / "pub.out", dir_ / "pub.err");
  ASSERT_GT(publisher_pid_, 0);
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (read_file(dir_ / "pub.out").find("resumed") == std::string::npos &&
         std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_NE(read_file(dir_ / "pub.out").find("resumed"), std::string::npos)
      << read_file(dir_ / "pub.err");
  std::this_thread::sleep_for(std::chrono::milliseconds(1200));  // 1.2 s more at 500 Hz

  std::string metrics;
  ASSERT_NO_FATAL_FAILURE(metrics = check_metrics_and_pages(port, dir_));

  kill(monitor_pid_, SIGTERM);
  ASSERT_EQ(wait_exit(monitor_pid_, std::chrono::seconds(15)), 0)
      << read_file(dir_ / "monitor.err");
  monitor_pid_ = -1;

  // Stopped after the monitor, so every report saw the writers alive.
  kill(publisher_pid_, SIGTERM);
  ASSERT_EQ(wait_exit(publisher_pid_, std::chrono::seconds(15)), 0) << read_file(dir_ / "pub.err");
  publisher_pid_ = -1;

  // Samples sent before the pause, and in all (a loaded machine sends fewer than 500/s).
  std::smatch sent_match;
  const std::string pub_out = read_file(dir_ / "pub.out");
  ASSERT_TRUE(std::regex_search(pub_out, sent_match, std::regex("resumed after ([0-9]+)")));
  const double first_burst = std::stod(sent_match[1]);
  ASSERT_TRUE(std::regex_search(pub_out, sent_match, std::regex("\"sent\":([0-9]+)")));
  const double sent = std::stod(sent_match[1]);
  ASSERT_GT(first_burst, 100.0);

  const std::string summary = read_file(dir_ / "monitor.out");
  ASSERT_NE(summary.find("\"final\":true"), std::string::npos) << summary;
  const std::string lines = read_file(dir_ / "report.jsonl");
  EXPECT_GE(std::count(lines.begin(), lines.end(), '\n'), 4);

  ASSERT_NO_FATAL_FAILURE(check_topic_counts(summary, first_burst, sent));

  ASSERT_NO_FATAL_FAILURE(check_stage_latencies(summary, first_burst));

  // The publisher's own diagnostics reached the monitor.
  EXPECT_NE(summary.find("\"node\":\"test-publisher\""), std::string::npos) << summary;

  ASSERT_NO_FATAL_FAILURE(check_misses_attributed(summary, metrics));
}

// The two processes under tweezers-launch: the launch file's domain (overridden on the
// command line) and camera rate reach both, their lines come out prefixed, and when the
// required publisher ends the launcher stops the monitor, which prints its summary.
TEST_F(MonitorPipeline, RunsUnderTheLauncher) {
  const std::string domain = std::to_string(std::atoi(domain_.c_str()) + 1);
  std::ofstream(dir_ / "monitor.yaml") << "camera_rate_hz: 1000\nstate_rate_hz: 1000\n"
                                          "deadline_factor: 3\nreport_period_s: 0.5\n";
  std::ofstream(dir_ / "l.yaml") << "domain: 0\ncamera_rate_hz: 333.3333333\nstartup_s: 0.5\n"
                                    "processes:\n"
                                    "  - name: monitor\n"
                                    "    executable: tweezers-monitor\n"
                                    "    config: monitor.yaml\n"
                                    "    args: [\"--json\"]\n"
                                    "  - name: publisher\n"
                                    "    executable: " MONITOR_TEST_PUBLISHER
                                    "\n"
                                    "    required: true\n"
                                    "    args: [\"--rate\", \"500\", \"--run-s\", \"1\", "
                                    "\"--pause-ms\", \"0\", \"--max-s\", \"0.5\", "
                                    "\"--deadline-ms\", \"9\", \"--state-deadline-ms\", \"3\"]\n";
  const std::string launcher = (fs::path(monitor_).parent_path() / "tweezers-launch").string();
  monitor_pid_ = spawn({launcher, (dir_ / "l.yaml").string(), "--domain", domain},
                       dir_ / "launch.out", dir_ / "launch.err");
  ASSERT_GT(monitor_pid_, 0);
  ASSERT_EQ(wait_exit(monitor_pid_, std::chrono::seconds(40)), 0) << read_file(dir_ / "launch.err");
  monitor_pid_ = -1;
  const std::string out = read_file(dir_ / "launch.out");
  const std::string err = read_file(dir_ / "launch.err");
  EXPECT_NE(out.find("publisher | resumed after"), std::string::npos) << out << err;
  EXPECT_NE(err.find("required process 'publisher' exited with status 0"), std::string::npos)
      << err;
  const auto at = out.find("monitor   | {");
  ASSERT_NE(at, std::string::npos) << out << err;
  const std::string summary = out.substr(at + 12, out.find('\n', at) - at - 12);
  const std::string features = object_with(summary, "\"topic\":\"vision/features\"");
  // 3 periods at 333.33 Hz: the camera rate the launch file gave every process.
  EXPECT_NEAR(number(features, "deadline_ms"), 9.0, 1e-3) << features;
  EXPECT_GE(number(features, "samples"), 400.0) << features;  // same domain: they met
  EXPECT_EQ(number(features, "incompatible_qos"), 0.0) << features;
}

TEST_F(MonitorPipeline, BadConfigurationIsRefusedWithFileAndKey) {
  std::ofstream(dir_ / "bad.yaml") << "camera_rate_hz: 500\nreport_period: 1\n";
  monitor_pid_ = spawn({monitor_, "--config", (dir_ / "bad.yaml").string(), "--domain", domain_},
                       dir_ / "out", dir_ / "err");
  EXPECT_EQ(wait_exit(monitor_pid_, std::chrono::seconds(10)), 1);
  monitor_pid_ = -1;
  EXPECT_NE(read_file(dir_ / "err").find("bad.yaml:2: key 'report_period': unknown key"),
            std::string::npos)
      << read_file(dir_ / "err");
  // A bad option value is a usage error (exit 2), under either name of the port option.
  std::ofstream(dir_ / "good.yaml") << "camera_rate_hz: 500\n";
  for (const char* option : {"--http-port", "--metrics-port"}) {
    monitor_pid_ = spawn(
        {monitor_, "--config", (dir_ / "good.yaml").string(), "--domain", domain_, option, "70000"},
        dir_ / "out", dir_ / "err");
    EXPECT_EQ(wait_exit(monitor_pid_, std::chrono::seconds(10)), 2) << option;
    monitor_pid_ = -1;
    EXPECT_NE(read_file(dir_ / "err").find(std::string(option) + " must be in [0, 65535]"),
              std::string::npos)
        << read_file(dir_ / "err");
  }
}

}  // namespace
