#pragma once
// Helpers of the dashboard's browser test: find Chromium, read what the page shows.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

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

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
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
