#pragma once
// Where a result came from, for every JSON report (trials, monitor, benchmarks): the
// build (commit, dirty tree, Fast DDS, compiler, build type), the machine (host, kernel,
// CPU), the run (command line, wall-clock start) and a SHA-256 of each configuration file
// it read, so a figure can be traced to what produced it and re-run.
#include <chrono>
#include <string>
#include <utility>
#include <vector>

#include "common/json.hpp"

namespace tweezers::common {

struct Provenance {
  std::string commit;
  bool dirty = false;
  std::string host;
  std::string kernel;  // "Linux 6.1.0-18-amd64 #1 SMP ... x86_64"
  std::string cpu;     // model name, with the count of online CPUs
  std::string fastdds_version;
  std::string compiler;
  std::string build_type;
  std::vector<std::string> command_line;
  std::string started_at;  // ISO 8601, UTC, the process's start
  // Per configuration file: its path as given and the SHA-256 of its bytes (hex), or
  // "unreadable: <reason>" where it could not be read.
  std::vector<std::pair<std::string, std::string>> config_sha256;
};

// This process's provenance: the command line and start time from /proc/self (so it can be
// taken at any time), the build's identity, and the listed configuration files hashed.
Provenance collect_provenance(const std::vector<std::string>& config_files);

// Writes the provenance as an object value (the caller writes the "provenance" key).
void write_provenance(JsonWriter& j, const Provenance& p);
std::string provenance_json(const Provenance& p);

// SHA-256 of a file's bytes as 64 hex digits; throws std::runtime_error naming the file.
std::string sha256_file(const std::string& path);
std::string sha256_hex(const std::string& bytes);

// "2026-12-20T11:22:01.123Z" (UTC, milliseconds).
std::string iso8601_utc(std::chrono::system_clock::time_point t);

}  // namespace tweezers::common
