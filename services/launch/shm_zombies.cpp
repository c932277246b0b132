#include "services/launch/shm_zombies.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <vector>

namespace tweezers::launch {

namespace {

namespace fs = std::filesystem;

bool all_of(const std::string& s, std::size_t from, std::size_t to, int (*pred)(int)) {
  if (to <= from) return false;
  for (std::size_t i = from; i < to; ++i) {
    if (!pred(static_cast<unsigned char>(s[i]))) return false;
  }
  return true;
}

// "fastrtps_" + 16 [0-9a-z] + "_el": a transport segment's lock.
bool segment_lock(const std::string& n) {
  return n.size() == 9 + 16 + 3 && n.rfind("fastrtps_", 0) == 0 &&
         n.compare(n.size() - 3, 3, "_el") == 0 &&
         all_of(n, 9, 25, [](int c) { return (std::isdigit(c) || std::islower(c)) ? 1 : 0; });
}

// "fastrtps_port" + up to 5 digits + "_el": a port's lock.
bool port_lock(const std::string& n) {
  return n.rfind("fastrtps_port", 0) == 0 && n.size() > 16 && n.size() <= 13 + 5 + 3 &&
         n.compare(n.size() - 3, 3, "_el") == 0 && all_of(n, 13, n.size() - 3, std::isdigit);
}

// True when nobody holds the lock (its owner is gone).
bool unowned(const fs::path& lock) {
  const int fd = ::open(lock.c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) return false;
  const bool free = ::flock(fd, LOCK_EX | LOCK_NB) == 0;
  ::close(fd);
  return free;
}

void remove_quietly(const fs::path& p) {
  std::error_code ec;
  fs::remove(p, ec);
}

void remove_port(const fs::path& dir, const std::string& base) {
  for (const std::string& n : {base, base + "_el", base + "_sl", "sem." + base + "_mutex"}) {
    remove_quietly(dir / n);
  }
}

// "fastrtps_portN" (the port's segment) with N in the domain's range; -1 otherwise.
long domain_port(const std::string& n, int domain) {
  if (domain < 0 || n.rfind("fastrtps_port", 0) != 0 || n.size() <= 13 || n.size() > 18 ||
      !all_of(n, 13, n.size(), std::isdigit)) {
    return -1;
  }
  const long port = std::stol(n.substr(13));
  const long first = 7400 + 250L * domain;
  return port >= first && port < first + 250 ? port : -1;
}

}  // namespace

ZombieClean remove_fastdds_zombies(const std::string& dir, int domain) {
  ZombieClean out;
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) names.push_back(e.path().filename());
  for (const std::string& n : names) {
    const bool segment = segment_lock(n);
    const bool port = !segment && port_lock(n);
    if ((!segment && !port) || !unowned(fs::path(dir) / n)) continue;
    const std::string base = n.substr(0, n.size() - 3);
    if (port) {
      remove_port(dir, base);
      ++out.ports;
    } else {
      remove_quietly(fs::path(dir) / base);
      remove_quietly(fs::path(dir) / n);
      ++out.segments;
    }
  }
  for (const std::string& n : names) {
    if (domain_port(n, domain) < 0) continue;
    const fs::path lock = fs::path(dir) / (n + "_el");
    std::error_code lec;
    if (fs::exists(lock, lec) && !unowned(lock)) continue;  // a listener holds it
    if (!fs::exists(fs::path(dir) / n, lec)) continue;      // removed above as a zombie
    remove_port(dir, n);
    ++out.ports;
  }
  return out;
}

namespace {

// "fast_datasharing_01.0f.hh.hh.pp.pp.": the two bytes after vendor and host id.
bool pool_of(const std::string& n, int pid) {
  static const std::string prefix = "fast_datasharing_";
  if (n.rfind(prefix, 0) != 0 || n.size() < prefix.size() + 18) return false;
  char want[8];
  std::snprintf(want, sizeof want, "%02x.%02x.", pid & 0xff, (pid >> 8) & 0xff);
  return n.compare(prefix.size() + 12, 6, want) == 0;
}

// The names in `names` that some live process maps now.
std::set<std::string> mapped_by_anyone(const std::set<std::string>& names) {
  std::set<std::string> out;
  std::error_code ec;
  for (const auto& proc : fs::directory_iterator("/proc", ec)) {
    const std::string pid = proc.path().filename();
    if (pid.empty() || !std::isdigit(static_cast<unsigned char>(pid[0]))) continue;
    std::ifstream maps(proc.path() / "maps");
    std::string line;
    while (std::getline(maps, line)) {
      const auto at = line.find("/dev/shm/");
      if (at == std::string::npos) continue;
      const std::string name = line.substr(at + 9);
      if (names.count(name)) out.insert(name);
    }
  }
  return out;
}

}  // namespace

int remove_datasharing_of(int pid, const std::string& dir) {
  std::set<std::string> pools;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename();
    if (pool_of(n, pid)) pools.insert(n);
  }
  if (pools.empty()) return 0;
  const std::set<std::string> in_use = mapped_by_anyone(pools);
  int removed = 0;
  for (const std::string& n : pools) {
    if (in_use.count(n)) continue;
    remove_quietly(fs::path(dir) / n);
    ++removed;
  }
  return removed;
}

}  // namespace tweezers::launch
