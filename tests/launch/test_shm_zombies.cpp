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
