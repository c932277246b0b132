#pragma once
// Security directories for the tests, made by the project's script into the test's temp
// dir: the deployment's (legit), another CA's (rogue, with a forged permissions document
// granting the monitor hand/joint_command), and a mix of the two (a valid identity with
// the forged permissions).
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/test_env.hpp"

namespace security_test {

using tweezers::test::source_path;
using tweezers::test::test_domain;

// A fresh directory under the test's temp dir, unique per process.
inline std::string fresh_dir(const std::string& name) {
  const std::string dir =
      ::testing::TempDir() + "tweezers_security_" + std::to_string(::getpid()) + "_" + name;
  std::filesystem::remove_all(dir);
  return dir;
}

inline void make_security(const std::string& dir, const std::string& extra = "") {
  const std::string cmd =
      "bash " + source_path("scripts/make_security.sh") + " " + dir + " " + extra + " >/dev/null";
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("failed: " + cmd);
}

// What an intruder who made its own CA would sign: the monitor (and a servo and a sim of
// its own) allowed everything on hand/joint_command.
inline std::string forged_permissions(const std::string& path) {
  std::ofstream out(path);
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<dds><permissions>\n";
  for (const char* id : {"monitor", "servo", "sim"}) {
    out << "<grant name=\"" << id << "\"><subject_name>CN=" << id
        << ",O=tweezers</subject_name>"
           "<validity><not_before>2024-01-01T00:00:00</not_before>"
           "<not_after>2036-01-01T00:00:00</not_after></validity>"
           "<allow_rule><domains><id_range><min>0</min><max>232</max></id_range></domains>"
           "<publish><topics><topic>*</topic></topics></publish>"
           "<subscribe><topics><topic>*</topic></topics></subscribe></allow_rule>"
           "<default>DENY</default></grant>\n";
  }
  out << "</permissions></dds>\n";
  return path;
}

struct Dirs {
  std::string legit;   // the deployment's
  std::string rogue;   // another CA, with the forged permissions
  std::string forged;  // the deployment's identities, the rogue CA's documents
};

inline Dirs make_dirs() {
  namespace fs = std::filesystem;
  Dirs d{fresh_dir("legit"), fresh_dir("rogue"), fresh_dir("forged")};
  make_security(d.legit);
  const std::string forged_xml = forged_permissions(fresh_dir("forged.xml"));
  make_security(d.rogue, "--ca-name 'rogue CA' --permissions " + forged_xml);
  fs::copy(d.legit, d.forged);
  for (const char* f : {"permissions_ca.pem", "permissions.p7s", "governance.p7s"}) {
    fs::copy_file(fs::path(d.rogue) / f, fs::path(d.forged) / f,
                  fs::copy_options::overwrite_existing);
  }
  return d;
}

}  // namespace security_test
