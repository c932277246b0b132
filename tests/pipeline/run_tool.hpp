#pragma once
// Runs a project executable and captures its stdout (stderr goes to the test log).
#include <array>
#include <cstdio>
#include <cstdlib>
#include <string>

struct ToolResult {
  int exit_code = -1;
  std::string out;
};

inline std::string bin(const std::string& name) {
  const char* dir = std::getenv("TWEEZERS_BIN_DIR");
  return std::string(dir ? dir : "build/bin") + "/" + name;
}

inline std::string source(const std::string& path) {
  const char* dir = std::getenv("TWEEZERS_SOURCE_DIR");
  return std::string(dir ? dir : ".") + "/" + path;
}

inline int test_domain() {
  const char* d = std::getenv("TWEEZERS_TEST_DOMAIN");
  return d ? std::atoi(d) : 11;
}

inline ToolResult run_tool(const std::string& command) {
  ToolResult r;
  FILE* p = popen(command.c_str(), "r");
  if (p == nullptr) return r;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}
