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

// Removes the zombie segments and ports in dir (/dev/shm on Linux). With a domain (>= 0),
// also the closed ports of that domain (no listener: no lock file or an unowned one),
// which Fast DDS keeps after every close for the next participant on the port: the
// domain's own range, 7400 + 250 domain .. + 249, so other domains' users are not touched.
ZombieClean remove_fastdds_zombies(const std::string& dir = "/dev/shm", int domain = -1);

// Removes the data-sharing pools ("fast_datasharing_GUIDPREFIX_ENTITY") of writers of the
// process `pid`, now dead: the GUID prefix carries the low 16 bits of its writer's pid
// (bytes 4 and 5, little-endian). A pool that a live process still maps (another process
// whose pid shares those bits) is left alone. Returns how many were removed.
int remove_datasharing_of(int pid, const std::string& dir = "/dev/shm");

}  // namespace tweezers::launch
