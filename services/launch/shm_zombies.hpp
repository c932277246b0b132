#pragma once
// Fast DDS shared-memory files whose owner has died: a SIGKILLed process cannot remove its
// transport segment and ports, and nobody else does. Each segment and port has a lock file
// ("NAME_el") its owner holds (flock) while it lives; a lock that can be taken marks a
// zombie, the rule of Fast DDS's own `fastdds shm clean`. Live users' files are never
// touched, whoever they belong to.
#include <string>

namespace tweezers::launch {

struct ZombieClean {
  int segments = 0;  // transport segments removed (with their lock files)
  int ports = 0;     // ports removed (segment, lock files and mutex)
};

// Removes the zombie segments and ports in dir (/dev/shm on Linux).
ZombieClean remove_fastdds_zombies(const std::string& dir = "/dev/shm");

}  // namespace tweezers::launch
