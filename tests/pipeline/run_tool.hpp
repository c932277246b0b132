#pragma once
// Runs a project executable and captures its stdout (stderr goes to the test log).
#include <array>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "tests/support/test_env.hpp"

struct ToolResult {
  int exit_code = -1;
  std::string out;
};

using tweezers::test::bin_path;
using tweezers::test::source_path;
using tweezers::test::test_domain;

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
