#pragma once
// A headless Chromium driven over the DevTools protocol on a pipe (--remote-debugging-pipe:
// it reads commands on fd 3 and writes answers and events on fd 4, each a JSON text ended
// by a NUL), so a test decides when to read the page, instead of --dump-dom deciding for
// it at the load event. Script errors are collected from Runtime and Log events.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace tweezers::test {

class DevTools {
 public:
  // Starts the browser (its stderr into log) and opens one page on url, width x height.
  DevTools(const std::string& chromium, const std::filesystem::path& profile,
           const std::filesystem::path& log, const std::string& url, int width, int height) {
    int to_child[2], from_child[2];
    if (::pipe2(to_child, O_CLOEXEC) != 0 || ::pipe2(from_child, O_CLOEXEC) != 0) {
      throw std::runtime_error("pipe");
    }
    const std::vector<std::string> args = {chromium,
                                           "--headless",
                                           "--no-sandbox",  // root (CI) cannot use the sandbox
                                           "--disable-gpu",
                                           "--no-first-run",
                                           "--disable-extensions",
                                           "--mute-audio",
                                           "--disable-background-networking",
                                           "--disable-background-timer-throttling",
                                           "--disable-renderer-backgrounding",
                                           "--hide-scrollbars",
                                           "--remote-debugging-pipe",
                                           "--enable-logging=stderr",
                                           "--v=0",
                                           "--user-data-dir=" + profile.string(),
                                           "about:blank"};
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(to_child[0], 100);
      ::dup2(from_child[1], 101);
      ::dup2(100, 3);
      ::dup2(101, 4);
      const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      ::close(100);
      ::close(101);
      std::vector<char*> argv;
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    ::close(to_child[0]);
    ::close(from_child[1]);
    write_fd_ = to_child[1];
    read_fd_ = from_child[0];
    const auto target = call("Target.createTarget", {{"url", "about:blank"}});
    const std::string id = target["targetId"];
    session_ = call("Target.attachToTarget", {{"targetId", id}, {"flatten", true}})["sessionId"];
    call("Runtime.enable", {}, true);
    call("Log.enable", {}, true);
    call("Page.enable", {}, true);
    call("Emulation.setDeviceMetricsOverride",
         {{"width", width}, {"height", height}, {"deviceScaleFactor", 1}, {"mobile", false}}, true);
    call("Page.navigate", {{"url", url}}, true);
  }
  ~DevTools() {
    if (write_fd_ >= 0) send({{"id", ++id_}, {"method", "Browser.close"}});
    for (int i = 0; i < 100 && ::waitpid(pid_, nullptr, WNOHANG) == 0; ++i) {
      ::usleep(50'000);
    }
    if (::kill(pid_, 0) == 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    ::close(write_fd_);
    ::close(read_fd_);
  }
  DevTools(const DevTools&) = delete;
  DevTools& operator=(const DevTools&) = delete;

  // Runs a command (on the page when on_page) and returns its result; throws on an error
  // answer or when none comes within 30 s.
  nlohmann::json call(const std::string& method, const nlohmann::json& params = {},
                      bool on_page = false) {
    nlohmann::json message = {{"id", ++id_}, {"method", method}};
    if (!params.is_null() && !params.empty()) message["params"] = params;
    if (on_page) message["sessionId"] = session_;
    send(message);
    const int want = id_;
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (std::chrono::steady_clock::now() < end) {
      for (auto& m : receive(200)) {
        if (m.contains("id") && m["id"] == want) {
          if (m.contains("error")) throw std::runtime_error(method + ": " + m["error"].dump());
          return m.value("result", nlohmann::json::object());
        }
        note(m);
      }
    }
    throw std::runtime_error(method + ": no answer from the browser");
  }
  // Keeps reading events for the given time (the page runs meanwhile either way).
  void pump(std::chrono::milliseconds for_how_long) {
    const auto end = std::chrono::steady_clock::now() + for_how_long;
    while (std::chrono::steady_clock::now() < end) {
      for (auto& m : receive(100)) note(m);
    }
  }
  std::string evaluate(const std::string& expression) {
    const auto r =
        call("Runtime.evaluate", {{"expression", expression}, {"returnByValue", true}}, true);
    const auto& v = r["result"]["value"];
    return v.is_string() ? v.get<std::string>() : v.dump();
  }
  std::string dom() { return evaluate("document.documentElement.outerHTML"); }
  // A PNG of the page as it is now.
  void screenshot(const std::filesystem::path& png) {
    const std::string b64 = call("Page.captureScreenshot", {{"format", "png"}}, true)["data"];
    std::ofstream(png, std::ios::binary) << decode_base64(b64);
  }
  // Exceptions thrown on the page and console errors, one a line.
  const std::string& script_errors() const { return errors_; }

 private:
  void send(const nlohmann::json& message) {
    const std::string text = message.dump() + '\0';
    std::size_t sent = 0;
    while (sent < text.size()) {
      const ssize_t n = ::write(write_fd_, text.data() + sent, text.size() - sent);
      if (n <= 0) throw std::runtime_error("the browser closed its pipe");
      sent += static_cast<std::size_t>(n);
    }
  }
  std::vector<nlohmann::json> receive(int timeout_ms) {
    std::vector<nlohmann::json> out;
    pollfd p{read_fd_, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) > 0) {
      char buf[65536];
      const ssize_t n = ::read(read_fd_, buf, sizeof buf);
      if (n <= 0) throw std::runtime_error("the browser exited");
      buffer_.append(buf, static_cast<std::size_t>(n));
    }
    for (auto nul = buffer_.find('\0'); nul != std::string::npos; nul = buffer_.find('\0')) {
      out.push_back(nlohmann::json::parse(buffer_.substr(0, nul), nullptr, false));
      buffer_.erase(0, nul + 1);
    }
    return out;
  }
  void note(const nlohmann::json& m) {
    if (!m.contains("method")) return;
    const std::string method = m["method"];
    if (method == "Runtime.exceptionThrown") {
      errors_ += "exception: " + m["params"]["exceptionDetails"].dump() + "\n";
    } else if (method == "Runtime.consoleAPICalled" && m["params"]["type"] == "error") {
      errors_ += "console.error: " + m["params"]["args"].dump() + "\n";
    } else if (method == "Log.entryAdded" && m["params"]["entry"]["level"] == "error") {
      const auto& e = m["params"]["entry"];
      // The camera view's 503 before the first picture is an answer, not a script error.
      if (e.value("source", "") == "network") return;
      errors_ += "log: " + e.dump() + "\n";
    }
  }
  static std::string decode_base64(const std::string& in) {
    std::string out;
    int value = 0, bits = -8;
    for (const unsigned char c : in) {
      int d = -1;
      if (c >= 'A' && c <= 'Z') d = c - 'A';
      if (c >= 'a' && c <= 'z') d = c - 'a' + 26;
      if (c >= '0' && c <= '9') d = c - '0' + 52;
      if (c == '+') d = 62;
      if (c == '/') d = 63;
      if (d < 0) continue;
      value = ((value << 6) | d) & 0xFFFFFF;
      bits += 6;
      if (bits >= 0) {
        out.push_back(static_cast<char>((value >> bits) & 0xFF));
        bits -= 8;
      }
    }
    return out;
  }

  pid_t pid_ = -1;
  int write_fd_ = -1, read_fd_ = -1;
  int id_ = 0;
  std::string session_;
  std::string buffer_;
  std::string errors_;
};

}  // namespace tweezers::test
