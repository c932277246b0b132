#include "services/launch/shm_zombies.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cctype>
#include <filesystem>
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

}  // namespace

ZombieClean remove_fastdds_zombies(const std::string& dir) {
  ZombieClean out;
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) names.push_back(e.path().filename());
  for (const std::string& n : names) {
    const bool segment = segment_lock(n);
    const bool port = !segment && port_lock(n);
    if ((!segment && !port) || !unowned(fs::path(dir) / n)) continue;
    const std::string base = n.substr(0, n.size() - 3);
    remove_quietly(fs::path(dir) / base);
    remove_quietly(fs::path(dir) / n);
    if (port) {
      remove_quietly(fs::path(dir) / (base + "_sl"));
      remove_quietly(fs::path(dir) / ("sem." + base + "_mutex"));
      ++out.ports;
    } else {
      ++out.segments;
    }
  }
  return out;
}

}  // namespace tweezers::launch
