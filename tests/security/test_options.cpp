// The security hook's choices on plain data: which files, which identity, and a clear
// refusal when something is missing (no DDS here).
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "security_dirs.hpp"
#include "services/runtime/node.hpp"
#include "services/runtime/security.hpp"

namespace tr = tweezers::runtime;
namespace fs = std::filesystem;

namespace {

// A directory with the shared files and one identity's, as empty placeholders.
std::string placeholder_dir(const std::string& name, const std::string& identity) {
  const std::string dir = security_test::fresh_dir(name);
  fs::create_directories(dir);
  const std::vector<std::string> files = {"identity_ca.pem",      "permissions_ca.pem",
                                          "governance.p7s",       "permissions.p7s",
                                          identity + ".cert.pem", identity + ".key.pem"};
  for (const auto& f : files) {
    std::ofstream(dir + "/" + f) << "x";
  }
  return dir;
}

std::string error_of(const tr::SecurityOptions& o, const std::string& node) {
  try {
    tr::resolve_security(o, node);
  } catch (const tr::RuntimeError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(SecurityOptions, OffWithoutADirectory) {
  ::unsetenv("TWEEZERS_SECURITY_DIR");
  EXPECT_FALSE(tr::resolve_security({}, "servo").has_value());
}

TEST(SecurityOptions, IdentityIsTheNodeNameUnlessGiven) {
  ::unsetenv("TWEEZERS_SECURITY_IDENTITY");
  const std::string dir = placeholder_dir("ident", "servo");
  const auto f = tr::resolve_security({.dir = dir}, "servo");
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->identity, "servo");
  EXPECT_EQ(fs::path(f->certificate).filename(), "servo.cert.pem");
  EXPECT_EQ(fs::path(f->private_key).filename(), "servo.key.pem");
  EXPECT_TRUE(fs::path(f->governance).is_absolute());
  const auto g = tr::resolve_security({.dir = dir, .identity = "servo"}, "servo-2");
  ASSERT_TRUE(g.has_value());
  EXPECT_EQ(g->identity, "servo");
}

TEST(SecurityOptions, EnvironmentGivesDirectoryAndIdentity) {
  const std::string dir = placeholder_dir("env", "tracker");
  ::setenv("TWEEZERS_SECURITY_DIR", dir.c_str(), 1);
  ::setenv("TWEEZERS_SECURITY_IDENTITY", "tracker", 1);
  const auto f = tr::resolve_security({}, "tracker-left");
  ::unsetenv("TWEEZERS_SECURITY_DIR");
  ::unsetenv("TWEEZERS_SECURITY_IDENTITY");
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->identity, "tracker");
}

TEST(SecurityOptions, PropertiesNameTheBuiltinPlugins) {
  const std::string dir = placeholder_dir("props", "sim");
  const auto f = tr::resolve_security({.dir = dir}, "sim");
  ASSERT_TRUE(f.has_value());
  std::map<std::string, std::string> p;
  for (const auto& [k, v] : tr::security_properties(*f)) p[k] = v;
  EXPECT_EQ(p["dds.sec.auth.plugin"], "builtin.PKI-DH");
  EXPECT_EQ(p["dds.sec.access.plugin"], "builtin.Access-Permissions");
  EXPECT_EQ(p["dds.sec.crypto.plugin"], "builtin.AES-GCM-GMAC");
  EXPECT_EQ(p["dds.sec.auth.builtin.PKI-DH.identity_certificate"], "file://" + f->certificate);
  EXPECT_EQ(p["dds.sec.access.builtin.Access-Permissions.permissions"], "file://" + f->permissions);
}

TEST(SecurityOptions, MissingFilesAreNamed) {
  const std::string dir = placeholder_dir("missing", "servo");
  EXPECT_NE(error_of({.dir = dir}, "tracker").find("tracker.cert.pem"), std::string::npos);
  fs::remove(dir + "/governance.p7s");
  const std::string e = error_of({.dir = dir}, "servo");
  EXPECT_NE(e.find("governance.p7s"), std::string::npos) << e;
  EXPECT_NE(e.find("make_security.sh"), std::string::npos) << e;
  EXPECT_NE(error_of({.dir = dir + "/nope"}, "servo").find("does not exist"), std::string::npos);
}

TEST(SecurityOptions, IdentityCannotLeaveTheDirectory) {
  const std::string dir = placeholder_dir("escape", "servo");
  EXPECT_NE(error_of({.dir = dir, .identity = "../servo"}, "x").find("may hold only"),
            std::string::npos);
  EXPECT_NE(error_of({.dir = dir, .identity = ".hidden"}, "x").find("may hold only"),
            std::string::npos);
}

TEST(SecurityOptions, NodeRefusesBeforeMakingAParticipant) {
  tweezers::common::Logger log("test_security");
  tr::NodeOptions o{.name = "servo", .domain_id = 0};
  o.qos_file = security_test::source_path("config/qos/tweezers.xml");
  o.security = {.dir = security_test::fresh_dir("absent")};
  EXPECT_THROW(tr::Node(o, log), tr::RuntimeError);
}
