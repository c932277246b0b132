#pragma once
// The reference writer's files for test_mcap_interop: js/write.js (@mcap/core's McapWriter,
// CDR from Foxglove's OMG IDL serializer) run once under node, its expected.json, and a
// comparison of what this project decoded (as tweezers-topic echo prints it) with what
// the JS side wrote.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mcap_test_files.hpp"
#include "tests/support/test_env.hpp"

namespace tweezers::test {

struct Written {
  Written() = default;
  Written(Written&&) = default;
  // The files are ~110 MB (two of them hold every frame uncompressed): gone at exit.
  ~Written() {
    std::error_code ec;
    if (!dir.empty()) std::filesystem::remove_all(dir, ec);
    if (!dir.empty()) std::filesystem::remove(dir + ".log", ec);
  }
  std::string skip;  // why the files cannot be made here (no node, no node_modules)
  std::string error;
  std::string dir;
  nlohmann::json expected;
  const nlohmann::json* file(const std::string& name) const {
    for (const auto& f : expected["files"]) {
      if (f["name"] == name) return &f;
    }
    return nullptr;
  }
  std::string path(const std::string& name) const { return dir + "/" + name + ".mcap"; }
};

inline const Written& written() {
  static const Written w = [] {
    Written out;
    const std::string js = source_path("tests/record/js");
    if (std::system("node --version >/dev/null 2>&1") != 0) {
      out.skip = "needs node (Debian: nodejs) to run the reference MCAP writer";
      return out;
    }
    // Every package write.js takes (an older node_modules may lack the newer ones).
    const std::string resolve =
        "cd " + js + " && node -e \"for (const m of ['@mcap/core', '@foxglove/omgidl-parser', " +
        "'@foxglove/omgidl-serialization', '@foxglove/wasm-zstd', '@foxglove/crc', 'lz4js']) " +
        "require.resolve(m)\" >/dev/null 2>&1";
    if (std::system(resolve.c_str()) != 0) {
      out.skip = "needs " + js +
                 "/node_modules as package-lock.json has it: run scripts/setup.sh " +
                 "(npm ci there)";
      return out;
    }
    out.dir = ::testing::TempDir() + "mcap_interop_" + std::to_string(::getpid());
    const std::string log = out.dir + ".log";
    const std::string cmd = "node " + js + "/write.js " + out.dir + " " +
                            source_path("idl/tweezers.idl") + " >" + log + " 2>&1";
    if (std::system(cmd.c_str()) != 0) {
      out.error = "js/write.js failed: " + read_text(log);
      return out;
    }
    out.expected = nlohmann::json::parse(read_text(out.dir + "/expected.json"));
    return out;
  }();
  return w;
}

// Compares two numbers the way they were written: integers exactly (64-bit), otherwise as
// doubles, exactly too (both sides print the shortest form that reads back the same).
inline bool same_number(const nlohmann::json& a, const nlohmann::json& b) {
  if (a.is_number_unsigned() && b.is_number_unsigned()) {
    return a.get<std::uint64_t>() == b.get<std::uint64_t>();
  }
  if (a.is_number_integer() && b.is_number_integer()) {
    return a.get<std::int64_t>() == b.get<std::int64_t>();
  }
  return a.get<double>() == b.get<double>();
}

inline nlohmann::json json_array(std::initializer_list<nlohmann::json> v) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& x : v) a.push_back(x);
  return a;
}

// What this project decoded (ours, as tweezers-topic echo prints it) against what was
// written (sent): every field of each is in the other, with the same value. echo prints
// a joint array's first `count` entries and system/trial's command by name.
inline void compare(const nlohmann::json& ours, const nlohmann::json& sent, const std::string& at,
                    std::vector<std::string>& diffs, const nlohmann::json* parent = nullptr) {
  const auto differ = [&](const std::string& why) {
    diffs.push_back(at + ": " + why + " (ours " + ours.dump() + ", written " + sent.dump() + ")");
  };
  // echo's two compact forms: a Vec3 as [x, y, z], Diagnostics counters as {name: value}.
  if (ours.is_array() && sent.is_object() && sent.size() == 3 && sent.contains("x")) {
    return compare(ours, json_array({sent["x"], sent["y"], sent["z"]}), at, diffs);
  }
  if (ours.is_object() && sent.is_array() && at.ends_with(".counters")) {
    nlohmann::json named = nlohmann::json::object();
    for (const auto& c : sent) named[c["name"].get<std::string>()] = c["value"];
    return compare(ours, named, at, diffs);
  }
  if (ours.is_object()) {
    if (!sent.is_object()) return differ("not an object");
    for (const auto& [k, v] : sent.items()) {
      if (!ours.contains(k)) diffs.push_back(at + "." + k + ": not in ours");
    }
    for (const auto& [k, v] : ours.items()) {
      if (!sent.contains(k)) diffs.push_back(at + "." + k + ": not written");
      if (sent.contains(k)) compare(v, sent[k], at + "." + k, diffs, &ours);
    }
  } else if (ours.is_array()) {
    if (!sent.is_array()) return differ("not an array");
    const bool to_count = parent != nullptr && parent->contains("count") &&
                          ours.size() == (*parent)["count"].get<std::size_t>();
    if (ours.size() != sent.size() && !(to_count && ours.size() <= sent.size())) {
      return differ("length");
    }
    for (std::size_t i = 0; i < ours.size(); ++i) {
      compare(ours[i], sent[i], at + "[" + std::to_string(i) + "]", diffs, &ours);
    }
  } else if (ours.is_string() && sent.is_number() && at.ends_with(".command")) {
    if (ours != (sent.get<int>() == 0 ? "start" : "stop")) differ("trial command");
  } else if (ours.is_number() && sent.is_number()) {
    if (!same_number(ours, sent)) differ("value");
  } else if (ours != sent) {
    differ("value");
  }
}

// The expected messages of one topic, in file order, among the first n (all: n < 0).
inline std::vector<const nlohmann::json*> of_topic(const nlohmann::json& messages,
                                                   const std::string& topic, long n = -1) {
  std::vector<const nlohmann::json*> out;
  for (std::size_t i = 0; i < messages.size() && (n < 0 || i < static_cast<std::size_t>(n)); ++i) {
    if (messages[i]["topic"] == topic) out.push_back(&messages[i]);
  }
  return out;
}

struct Ran {
  int rc = -1;
  std::string out, err;
};

// Runs a shell command: its exit code, stdout and stderr.
inline Ran run(const std::string& cmd) {
  static int n = 0;
  const std::string err_file = ::testing::TempDir() + "interop_err_" + std::to_string(::getpid()) +
                               "_" + std::to_string(n++);
  Ran r;
  FILE* p = ::popen((cmd + " 2>" + err_file).c_str(), "r");
  if (p == nullptr) return r;
  char buf[65536];
  std::size_t got = 0;
  while ((got = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, got);
  const int status = ::pclose(p);
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = read_text(err_file);
  std::remove(err_file.c_str());
  return r;
}

inline std::vector<nlohmann::json> json_lines(const std::string& text) {
  std::vector<nlohmann::json> out;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t end = text.find('\n', at);
    const std::string line = text.substr(at, end == std::string::npos ? end : end - at);
    if (!line.empty()) out.push_back(nlohmann::json::parse(line, nullptr, false));
    if (end == std::string::npos) break;
    at = end + 1;
  }
  return out;
}

}  // namespace tweezers::test
