// Zombie Fast DDS files (lock not held: the owner is dead) are removed; a held lock, other
// names and other files are left alone. On a temporary folder, not /dev/shm.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "services/launch/shm_zombies.hpp"

namespace fs = std::filesystem;

namespace {

void touch(const fs::path& p) {
  std::ofstream(p) << "x";
}

}  // namespace

TEST(ShmZombies, RemovesOnlyFilesWhoseLockNobodyHolds) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("zombies_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string dead = "fastrtps_0123456789abcdef";
  const std::string live = "fastrtps_fedcba9876543210";
  for (const auto& n : {dead, dead + "_el", live, live + "_el", std::string("fastrtps_port7411"),
                        std::string("fastrtps_port7411_el"), std::string("fastrtps_port7411_sl"),
                        std::string("sem.fastrtps_port7411_mutex"),
                        std::string("fast_datasharing_x"), std::string("other_el")}) {
    touch(dir / n);
  }
  const int held = ::open((dir / (live + "_el")).c_str(), O_RDWR);
  ASSERT_GE(held, 0);
  ASSERT_EQ(::flock(held, LOCK_EX | LOCK_NB), 0);

  const tweezers::launch::ZombieClean z = tweezers::launch::remove_fastdds_zombies(dir.string());
  EXPECT_EQ(z.segments, 1);
  EXPECT_EQ(z.ports, 1);
  EXPECT_FALSE(fs::exists(dir / dead));
  EXPECT_FALSE(fs::exists(dir / (dead + "_el")));
  EXPECT_FALSE(fs::exists(dir / "fastrtps_port7411"));
  EXPECT_FALSE(fs::exists(dir / "fastrtps_port7411_sl"));
  EXPECT_FALSE(fs::exists(dir / "sem.fastrtps_port7411_mutex"));
  EXPECT_TRUE(fs::exists(dir / live));
  EXPECT_TRUE(fs::exists(dir / (live + "_el")));
  EXPECT_TRUE(fs::exists(dir / "fast_datasharing_x"));
  EXPECT_TRUE(fs::exists(dir / "other_el"));
  ::close(held);
  fs::remove_all(dir);
}

TEST(ShmZombies, ClosedPortsOfTheDomainOnlyAreRemovedWhenOneIsGiven) {
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("zombie_ports_" + std::to_string(getpid()));
  fs::create_directories(dir);
  // Domain 42: ports 17900..18149. 17910 closed (no lock), 17912 listened on, 7410 another
  // domain's.
  for (const char* n : {"fastrtps_port17910", "sem.fastrtps_port17910_mutex", "fastrtps_port17912",
                        "fastrtps_port17912_el", "fastrtps_port7410"}) {
    touch(dir / n);
  }
  const int held = ::open((dir / "fastrtps_port17912_el").c_str(), O_RDWR);
  ASSERT_GE(held, 0);
  ASSERT_EQ(::flock(held, LOCK_EX | LOCK_NB), 0);
  EXPECT_EQ(tweezers::launch::remove_fastdds_zombies(dir.string()).ports, 0);
  EXPECT_TRUE(fs::exists(dir / "fastrtps_port17910"));
  EXPECT_EQ(tweezers::launch::remove_fastdds_zombies(dir.string(), 42).ports, 1);
  EXPECT_FALSE(fs::exists(dir / "fastrtps_port17910"));
  EXPECT_FALSE(fs::exists(dir / "sem.fastrtps_port17910_mutex"));
  EXPECT_TRUE(fs::exists(dir / "fastrtps_port17912"));
  EXPECT_TRUE(fs::exists(dir / "fastrtps_port7410"));
  ::close(held);
  fs::remove_all(dir);
}

TEST(ShmZombies, DataSharingPoolsOfADeadPidOnly) {
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("zombie_pools_" + std::to_string(getpid()));
  fs::create_directories(dir);
  // pid 15814 = 0x3dc6: bytes c6.3d after vendor (01.0f) and host (78.fd).
  const std::string dead = "fast_datasharing_01.0f.78.fd.c6.3d.75.eb.00.00.00.00_0.0.4.4";
  const std::string other = "fast_datasharing_01.0f.78.fd.c7.3d.75.eb.00.00.00.00_0.0.4.4";
  touch(dir / dead);
  touch(dir / other);
  EXPECT_EQ(tweezers::launch::remove_datasharing_of(15814, dir.string()), 1);
  EXPECT_FALSE(fs::exists(dir / dead));
  EXPECT_TRUE(fs::exists(dir / other));
  fs::remove_all(dir);
}
