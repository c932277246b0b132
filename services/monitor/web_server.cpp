#include "services/monitor/web_server.hpp"

#include <arpa/inet.h>
#include <httplib.h>
#include <sys/socket.h>

#include <chrono>
#include <cstdint>
#include <stdexcept>

#include "common/clock.hpp"
#include "services/monitor/background_thread.hpp"
#include "services/monitor/web_assets.hpp"

namespace tweezers::monitor {

namespace {

// Enough for three browsers (an event stream and a few keep-alive connections each)
// and a scraper; an idle pool thread costs nothing.
constexpr std::size_t kThreads = 32;
// A comment line on a quiet event stream once a second, so a closed client is noticed
// (a write to it fails) within a second or two.
constexpr int kKeepAliveRounds = 4;

constexpr std::chrono::milliseconds kCameraWait{1000};

// A picture id from the query; anything else counts as 0 (any picture is newer).
std::uint64_t parse_id(const std::string& text) {
  std::uint64_t id = 0;
  for (const char c : text) {
    if (c < '0' || c > '9' || id > UINT64_MAX / 10 - 1) return 0;
    id = id * 10 + static_cast<std::uint64_t>(c - '0');
  }
  return id;
}

// httplib's pool, its threads at nice 19: a client is served from what the pipeline
// leaves of the cores.
class BackgroundPool : public httplib::TaskQueue {
 public:
  explicit BackgroundPool(std::size_t threads) : pool_(threads) {}
  void enqueue(std::function<void()> fn) override {
    pool_.enqueue([fn = std::move(fn)] {
      thread_local const bool lowered = lower_this_thread();
      (void)lowered;
      fn();
    });
  }
  void shutdown() override { pool_.shutdown(); }

 private:
  httplib::ThreadPool pool_;
};

struct StreamCursor {
  bool first = true;
  DashboardState::Versions seen;
  int quiet_rounds = 0;
};

std::string sse(const char* event, const std::string& data) {
  return std::string("event: ") + event + "\ndata: " + data + "\n\n";
}

}  // namespace

WebServer::WebServer(const std::string& bind_address, int port, const DashboardState& state,
                     CameraView* camera)
    : state_(state), camera_(camera), server_(std::make_unique<httplib::Server>()) {
  const std::string where = bind_address + ":" + std::to_string(port);
  in_addr addr{};
  if (port < 0 || port > 65535 || inet_pton(AF_INET, bind_address.c_str(), &addr) != 1) {
    throw std::runtime_error("http endpoint " + where + ": not an IPv4 address and port");
  }
  server_->new_task_queue = [] { return new BackgroundPool(kThreads); };
  // httplib's default is SO_REUSEPORT, with which a second monitor on the same port
  // would share it silently; SO_REUSEADDR alone lets a restart rebind but refuses that.
  server_->set_socket_options([](int sock) {
    const int yes = 1;
    ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  server_->set_keep_alive_timeout(2);
  server_->set_read_timeout(2, 0);
  server_->set_write_timeout(2, 0);
  server_->set_payload_max_length(16384);
  routes();
  if (port == 0) {
    port_ = server_->bind_to_any_port(bind_address);
  } else if (server_->bind_to_port(bind_address, port)) {
    port_ = port;
  } else {
    port_ = -1;
  }
  if (port_ <= 0) throw std::runtime_error("http endpoint " + where + ": cannot listen");
  thread_ = std::thread([this] {
    lower_this_thread();
    server_->listen_after_bind();
  });
  // httplib's stop() does nothing until its loop runs: wait for it, so that a server
  // destroyed at once still stops.
  for (int i = 0; i < 5000 && !server_->is_running(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

WebServer::~WebServer() {
  stopping_.store(true);
  server_->stop();
  thread_.join();
}

void WebServer::publish_metrics(std::string text) {
  std::lock_guard lock(metrics_mutex_);
  metrics_.swap(text);
}

void WebServer::routes() {
  server_->set_logger([this](const httplib::Request&, const httplib::Response&) {
    requests_.fetch_add(1, std::memory_order_relaxed);
  });
  for (const WebAsset& a : web_assets()) {
    server_->Get(std::string(a.path), [a](const httplib::Request&, httplib::Response& res) {
      res.set_header("Cache-Control", "no-cache");
      res.set_content(a.body.data(), a.body.size(), std::string(a.content_type));
    });
  }
  server_->Get("/metrics", [this](const httplib::Request&, httplib::Response& res) {
    std::string text;
    {
      std::lock_guard lock(metrics_mutex_);
      text = metrics_;
    }
    res.set_content(std::move(text), "text/plain; version=0.0.4; charset=utf-8");
  });
  server_->Get("/api/state", [this](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-cache");
    res.set_content(state_.snapshot_json(common::monotonic_ns()), "application/json");
  });
  // /camera.jpg?after=ID waits (up to 1 s) for a picture newer than ID: the page asks
  // for the next one as soon as it has one, and gets them at the view's rate.
  server_->Get("/camera.jpg", [this](const httplib::Request& req, httplib::Response& res) {
    std::shared_ptr<const CameraImage> image;
    if (camera_ != nullptr && req.has_param("after")) {
      image = camera_->next_after(parse_id(req.get_param_value("after")), kCameraWait);
    } else if (camera_ != nullptr) {
      image = camera_->latest(common::monotonic_ns());
    }
    res.set_header("Cache-Control", "no-store");
    if (!image || image->jpeg.empty()) {
      res.status = 503;
      res.set_header("Retry-After", "1");
      res.set_content("no camera frame yet\n", "text/plain; charset=utf-8");
      return;
    }
    res.set_header("X-Frame-Seq", std::to_string(image->frame_seq));
    res.set_header("X-Image-Id", std::to_string(image->id));
    res.set_content(image->jpeg.data(), image->jpeg.size(), "image/jpeg");
  });
  route_events();
  server_->set_error_handler([](const httplib::Request&, httplib::Response& res) {
    if (res.status == 404) {
      res.set_content("not found: try / or /metrics\n", "text/plain; charset=utf-8");
    }
  });
}

void WebServer::route_events() {
  server_->Get("/events", [this](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-cache");
    res.set_header("X-Accel-Buffering", "no");
    auto cursor = std::make_shared<StreamCursor>();
    streams_.fetch_add(1);
    res.set_chunked_content_provider(
        "text/event-stream",
        [this, cursor](std::size_t, httplib::DataSink& sink) {
          if (stopping_.load()) return false;
          std::string out;
          if (cursor->first) {
            cursor->first = false;
            cursor->seen = state_.versions();
            out = "retry: 1000\n" + sse("snapshot", state_.snapshot_json(common::monotonic_ns()));
          } else {
            const auto v = state_.wait_for_news(cursor->seen, std::chrono::milliseconds(250));
            if (stopping_.load()) return false;
            if (v.report != cursor->seen.report) out += sse("report", state_.report_json());
            if (v.live != cursor->seen.live) {
              out += sse("live", state_.live_json(common::monotonic_ns()));
            }
            cursor->seen = v;
          }
          if (out.empty() && ++cursor->quiet_rounds >= kKeepAliveRounds) out = ": quiet\n\n";
          if (out.empty()) return true;
          cursor->quiet_rounds = 0;
          return sink.write(out.data(), out.size());
        },
        [this](bool) { streams_.fetch_sub(1); });
  });
}

}  // namespace tweezers::monitor
