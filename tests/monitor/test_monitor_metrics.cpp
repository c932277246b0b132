// Prometheus text formatting and the /metrics HTTP endpoint (a real socket on
// 127.0.0.1, no DDS).
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <regex>
#include <sstream>
#include <string>

#include "services/monitor/http_server.hpp"
#include "services/monitor/prometheus.hpp"

namespace m = tweezers::monitor;

namespace {

m::Report sample_report() {
  m::Report r;
  r.uptime_s = 12.5;
  m::TopicReport t;
  t.topic = "vision/features";
  t.deadline_ms = 4.0;
  t.rate_hz = 499.5;
  t.total.samples = 6000;
  t.total.deadline_missed = 12;
  t.total.alive_writers = 1;
  t.gap_missed = 11;
  r.topics.push_back(t);
  m::StageReport s;
  s.stage = "end_to_end";
  s.total = {1000, 640.0, 620.0, 910.0, 1500.0, 0.64};
  r.stages.push_back(s);
  m::NodeReport n;
  n.node = "trac\"ker";  // quotes must be escaped in labels
  n.loop_overruns = 2;
  n.topics.push_back({"camera/frame", false, 6000, 3, 0, 1, 0, 0});
  n.counters.emplace_back("frames_dropped", 4);
  r.nodes.push_back(n);
  return r;
}

std::string get(int port, const std::string& request) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  inet_pton(AF_INET, "127.0.0.1", &addr.sin_addr);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    ::close(fd);
    return "connect failed";
  }
  ::send(fd, request.data(), request.size(), 0);
  std::string out;
  char buf[4096];
  ssize_t n = 0;
  while ((n = ::recv(fd, buf, sizeof buf, 0)) > 0) out.append(buf, static_cast<std::size_t>(n));
  ::close(fd);
  return out;
}

}  // namespace

TEST(Prometheus, EscapesAndSanitizes) {
  EXPECT_EQ(m::escape_label("a\"b\\c\nd"), "a\\\"b\\\\c\\nd");
  EXPECT_EQ(m::sanitize_metric_name("camera/frame-1"), "camera_frame_1");
  EXPECT_EQ(m::sanitize_metric_name("9x"), "_9x");
}

TEST(Prometheus, EveryLineIsACommentOrAWellFormedSample) {
  const std::string text = m::format_prometheus(sample_report());
  const std::regex sample_line(
      R"(^[a-zA-Z_:][a-zA-Z0-9_:]*(\{([a-zA-Z_][a-zA-Z0-9_]*="([^"\\\n]|\\.)*",?)*\})? [-+0-9.eE]+(NaN)?$)");
  std::istringstream in(text);
  std::string line;
  int samples = 0;
  while (std::getline(in, line)) {
    if (line.rfind("# HELP ", 0) == 0 || line.rfind("# TYPE ", 0) == 0) continue;
    EXPECT_TRUE(std::regex_match(line, sample_line)) << line;
    ++samples;
  }
  EXPECT_GT(samples, 20);
  EXPECT_EQ(text.back(), '\n');
}

TEST(Prometheus, CarriesTheFiguresOfTheReport) {
  const std::string text = m::format_prometheus(sample_report());
  for (const char* expected : {
           "# TYPE tweezers_topic_deadline_missed_total counter\n",
           "tweezers_topic_deadline_missed_total{topic=\"vision/features\"} 12\n",
           "tweezers_topic_gap_missed_periods_total{topic=\"vision/features\"} 11\n",
           "tweezers_topic_rate_hz{topic=\"vision/features\"} 499.5\n",
           "tweezers_topic_deadline_seconds{topic=\"vision/features\"} 0.004\n",
           "tweezers_topic_alive_writers{topic=\"vision/features\"} 1\n",
           "# TYPE tweezers_stage_latency_seconds summary\n",
           "tweezers_stage_latency_seconds{stage=\"end_to_end\",quantile=\"0.99\"} 0.00091\n",
           "tweezers_stage_latency_seconds{stage=\"end_to_end\",quantile=\"1\"} 0.0015\n",
           "tweezers_stage_latency_seconds_count{stage=\"end_to_end\"} 1000\n",
           "tweezers_node_loop_overruns_total{node=\"trac\\\"ker\"} 2\n",
           "tweezers_node_topic_deadline_missed_total{node=\"trac\\\"ker\",topic=\"camera/frame\","
           "endpoint=\"reader\"} 3\n",
           "tweezers_node_counter_total{node=\"trac\\\"ker\",name=\"frames_dropped\"} 4\n",
       }) {
    EXPECT_NE(text.find(expected), std::string::npos) << expected;
  }
}

TEST(Http, AnswersOnlyGetMetrics) {
  EXPECT_EQ(m::answer_request("GET /metrics HTTP/1.1\r\nHost: x\r\n", "m 1\n").status, 200);
  EXPECT_EQ(m::answer_request("GET /metrics?x=1 HTTP/1.1\r\n", "m 1\n").body, "m 1\n");
  EXPECT_EQ(m::answer_request("GET / HTTP/1.1\r\n", "").status, 404);
  EXPECT_EQ(m::answer_request("GET /metricsx HTTP/1.1\r\n", "").status, 404);
  EXPECT_EQ(m::answer_request("POST /metrics HTTP/1.1\r\n", "").status, 405);
  EXPECT_EQ(m::answer_request("garbage", "").status, 400);
  EXPECT_TRUE(m::answer_request("HEAD /metrics HTTP/1.1\r\n", "m 1\n").body.empty());
  const std::string wire = m::serialize_response({200, "text/plain", "abc"});
  EXPECT_EQ(wire.rfind("HTTP/1.0 200 OK\r\n", 0), 0u);
  EXPECT_NE(wire.find("Content-Length: 3\r\n"), std::string::npos);
  EXPECT_EQ(wire.substr(wire.size() - 7), "\r\n\r\nabc");
}

TEST(Http, ServesThePublishedTextOverASocket) {
  m::MetricsServer server("127.0.0.1", 0);
  ASSERT_GT(server.port(), 0);
  server.publish("tweezers_x 1\n");
  const std::string ok = get(server.port(), "GET /metrics HTTP/1.1\r\nHost: localhost\r\n\r\n");
  EXPECT_EQ(ok.rfind("HTTP/1.0 200 OK", 0), 0u) << ok;
  EXPECT_NE(ok.find("Content-Type: text/plain; version=0.0.4"), std::string::npos);
  EXPECT_EQ(ok.substr(ok.size() - 13), "tweezers_x 1\n");
  server.publish("tweezers_x 2\n");
  EXPECT_NE(get(server.port(), "GET /metrics HTTP/1.0\r\n\r\n").find("tweezers_x 2"),
            std::string::npos);
  EXPECT_EQ(get(server.port(), "GET /other HTTP/1.0\r\n\r\n").rfind("HTTP/1.0 404", 0), 0u);
  EXPECT_EQ(server.requests(), 3u);
  EXPECT_THROW(m::MetricsServer("not-an-address", 0), std::runtime_error);
  // The port is taken: a clear error, not a silent failure.
  EXPECT_THROW(m::MetricsServer("127.0.0.1", server.port()), std::runtime_error);
}
