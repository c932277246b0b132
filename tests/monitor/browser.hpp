#pragma once
// Headless Chromium for the dashboard's browser test: find it, run it on a URL with a
// time limit, and read what it printed (the DOM on stdout, its log on stderr).
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace tweezers::test {

// The browser's path, or "" when none is installed.
inline std::string find_chromium() {
  for (const char* name : {"chromium", "chromium-browser", "google-chrome"}) {
    FILE* p = popen((std::string("command -v ") + name + " 2>/dev/null").c_str(), "r");
    if (p == nullptr) continue;
    char buf[512] = {};
    const bool found = std::fgets(buf, sizeof buf, p) != nullptr;
    pclose(p);
    if (found) {
      std::string path = buf;
      while (!path.empty() && (path.back() == '\n' || path.back() == '\r')) path.pop_back();
      return path;
    }
  }
  return "";
}

struct BrowserRun {
  int exit_code = -1;
  std::string out;  // --dump-dom: the DOM
  std::string err;  // --enable-logging=stderr: console lines among the rest
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs the browser headless on url until page_ms after its start (--timeout: the dump or
// screenshot is taken then, so the page has had page_ms less the browser's start-up to
// receive events), with its own profile in work_dir (runs never share state).
// extra: --dump-dom, --screenshot=..., ...
inline BrowserRun run_chromium(const std::string& chromium, const std::string& url,
                               const std::filesystem::path& work_dir, const std::string& tag,
                               int page_ms, const std::vector<std::string>& extra) {
  const auto profile = work_dir / ("profile-" + tag);
  std::filesystem::create_directories(profile);
  // --no-sandbox: the test may run as root (CI does), where Chromium's sandbox refuses.
  std::string cmd = "timeout 90 " + chromium +
                    " --headless --no-sandbox --disable-gpu --no-first-run"
                    " --disable-extensions --disable-background-networking --mute-audio"
                    // A headless page counts as in the background: without these its
                    // timers (the camera view's refresh) run once a second at most.
                    " --disable-background-timer-throttling --disable-renderer-backgrounding"
                    " --disable-backgrounding-occluded-windows"
                    " --enable-logging=stderr --v=0 --user-data-dir=" +
                    profile.string() + " --timeout=" + std::to_string(page_ms);
  for (const auto& e : extra) cmd += " " + e;
  const auto out = work_dir / (tag + ".out");
  const auto err = work_dir / (tag + ".err");
  cmd += " '" + url + "' > " + out.string() + " 2> " + err.string();
  BrowserRun r;
  const int status = std::system(cmd.c_str());
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

// The value of attribute name on the element with id (as --dump-dom prints it).
inline std::string dom_attribute(const std::string& dom, const std::string& id,
                                 const std::string& name) {
  const auto at = dom.find("id=\"" + id + "\"");
  if (at == std::string::npos) return "";
  const auto begin = dom.rfind('<', at);
  const auto end = dom.find('>', at);
  const std::string tag = dom.substr(begin, end - begin);
  std::smatch m;
  if (!std::regex_search(tag, m, std::regex(name + "=\"([^\"]*)\""))) return "";
  return m[1];
}

// The text inside the element with id, up to its first child or closing tag.
inline std::string dom_text(const std::string& dom, const std::string& id) {
  const auto at = dom.find("id=\"" + id + "\"");
  if (at == std::string::npos) return "";
  const auto begin = dom.find('>', at) + 1;
  return dom.substr(begin, dom.find('<', begin) - begin);
}

}  // namespace tweezers::test
