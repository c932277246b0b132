#include "common/provenance.hpp"

#include <openssl/evp.h>
#include <sys/utsname.h>
#include <unistd.h>

#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/build_info.hpp"

namespace tweezers::common {

namespace {

std::string read_text(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::vector<std::string> self_command_line() {
  const std::string raw = read_text("/proc/self/cmdline");
  std::vector<std::string> args;
  std::string current;
  for (char c : raw) {
    if (c == '\0') {
      args.push_back(std::move(current));
      current.clear();
    } else {
      current += c;
    }
  }
  if (!current.empty()) args.push_back(std::move(current));
  return args;
}

// The process's start on the wall clock: its start in clock ticks after boot
// (/proc/self/stat, field 22) plus the boot time (/proc/stat, btime). Whole seconds of
// boot time, so good to about a second; now, where /proc cannot say.
std::string self_started_at() {
  const auto now = std::chrono::system_clock::now();
  const std::string stat = read_text("/proc/self/stat");
  const auto close = stat.rfind(')');  // the command name may hold spaces
  if (close == std::string::npos) return iso8601_utc(now);
  std::istringstream fields(stat.substr(close + 2));
  std::string field;
  unsigned long long start_ticks = 0;
  for (int i = 3; i <= 22 && fields >> field; ++i) {
    if (i == 22) start_ticks = std::stoull(field);
  }
  unsigned long long btime = 0;
  std::istringstream proc_stat(read_text("/proc/stat"));
  for (std::string line; std::getline(proc_stat, line);) {
    if (line.rfind("btime ", 0) == 0) btime = std::stoull(line.substr(6));
  }
  const long ticks = ::sysconf(_SC_CLK_TCK);
  if (btime == 0 || start_ticks == 0 || ticks <= 0) return iso8601_utc(now);
  const auto start_ms = static_cast<long long>(btime) * 1000 +
                        static_cast<long long>(start_ticks * 1000 / static_cast<unsigned>(ticks));
  return iso8601_utc(std::chrono::system_clock::time_point(std::chrono::milliseconds(start_ms)));
}

std::string cpu_model() {
  std::istringstream info(read_text("/proc/cpuinfo"));
  std::string model = "unknown";
  for (std::string line; std::getline(info, line);) {
    if (line.rfind("model name", 0) == 0 || line.rfind("Model", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos && colon + 2 <= line.size()) model = line.substr(colon + 2);
      break;
    }
  }
  return model + " x " + std::to_string(::sysconf(_SC_NPROCESSORS_ONLN));
}

}  // namespace

std::string iso8601_utc(std::chrono::system_clock::time_point t) {
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(t.time_since_epoch());
  const std::time_t secs = static_cast<std::time_t>(ms.count() / 1000);
  std::tm tm{};
  ::gmtime_r(&secs, &tm);
  char buf[96];  // room for any int the fields could hold
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03lldZ", tm.tm_year + 1900,
                tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec,
                static_cast<long long>(ms.count() % 1000));
  return buf;
}

std::string sha256_hex(const std::string& bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int size = 0;
  if (EVP_Digest(bytes.data(), bytes.size(), digest, &size, EVP_sha256(), nullptr) != 1) {
    throw std::runtime_error("SHA-256 failed (OpenSSL)");
  }
  static constexpr char kHex[] = "0123456789abcdef";
  std::string hex;
  for (unsigned int i = 0; i < size; ++i) {
    hex += kHex[digest[i] >> 4];
    hex += kHex[digest[i] & 0xf];
  }
  return hex;
}

std::string sha256_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot read '" + path + "'");
  std::stringstream s;
  s << f.rdbuf();
  return sha256_hex(s.str());
}

Provenance collect_provenance(const std::vector<std::string>& config_files) {
  const BuildInfo& b = build_info();
  Provenance p;
  p.commit = b.commit;
  p.dirty = b.dirty;
  p.fastdds_version = b.fastdds_version;
  p.compiler = b.compiler;
  p.build_type = b.build_type;
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) == 0) p.host = host;
  utsname u{};
  if (::uname(&u) == 0) {
    p.kernel = std::string(u.sysname) + " " + u.release + " " + u.version + " " + u.machine;
  }
  p.cpu = cpu_model();
  p.command_line = self_command_line();
  p.started_at = self_started_at();
  for (const auto& file : config_files) {
    try {
      p.config_sha256.emplace_back(file, sha256_file(file));
    } catch (const std::exception& e) {
      p.config_sha256.emplace_back(file, std::string("unreadable: ") + e.what());
    }
  }
  return p;
}

void write_provenance(JsonWriter& j, const Provenance& p) {
  j.begin_object();
  j.key("commit").value(p.commit).key("dirty").value(p.dirty);
  j.key("host").value(p.host).key("kernel").value(p.kernel).key("cpu").value(p.cpu);
  j.key("fastdds_version").value(p.fastdds_version).key("compiler").value(p.compiler);
  j.key("build_type").value(p.build_type);
  j.key("command_line").array(p.command_line);
  j.key("started_at").value(p.started_at);
  j.key("config_sha256").begin_object();
  for (const auto& [file, hash] : p.config_sha256) j.key(file).value(hash);
  j.end_object();
  j.end_object();
}

std::string provenance_json(const Provenance& p) {
  JsonWriter j;
  write_provenance(j, p);
  return j.str();
}

}  // namespace tweezers::common
