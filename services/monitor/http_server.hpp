#pragma once
// A tiny single-threaded HTTP/1.0 server for GET /metrics (404 for anything else, 405
// for other methods). It serves the last text published to it, so a scrape never
// waits on the DDS side and the DDS side never waits on a scrape: the report thread
// swaps in a new string under a mutex, the server thread copies it per request. One
// connection at a time, each with a short read deadline, so a stalled client cannot
// hold it for long.
#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>

namespace tweezers::monitor {

struct HttpResponse {
  int status = 200;
  std::string content_type;
  std::string body;
};

// The request line and what to answer with (plain data: tested without sockets).
// request_head is the text up to the blank line.
HttpResponse answer_request(std::string_view request_head, const std::string& metrics);
std::string serialize_response(const HttpResponse& r);

class MetricsServer {
 public:
  // Binds and listens at once (throws std::runtime_error naming the address on
  // failure); port 0 picks a free port (see port()).
  MetricsServer(const std::string& bind_address, int port);
  ~MetricsServer();
  MetricsServer(const MetricsServer&) = delete;
  MetricsServer& operator=(const MetricsServer&) = delete;

  void publish(std::string metrics_text);
  int port() const noexcept { return port_; }
  std::uint64_t requests() const noexcept { return requests_.load(); }

 private:
  void serve();
  void handle(int client);
  int listen_fd_ = -1;
  int port_ = 0;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> requests_{0};
  std::mutex mutex_;
  std::string metrics_;
  std::thread thread_;
};

}  // namespace tweezers::monitor
