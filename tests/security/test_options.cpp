// The security hook's choices on plain data: which files, which identity, and a clear
// refusal naming the file when something is missing or bad (no DDS here).
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "runtime/node.hpp"
#include "runtime/security.hpp"
#include "runtime/security_check.hpp"
#include "security_dirs.hpp"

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

namespace {

// The error check_security_files gives for the servo's files in dir ("" when none).
std::string check_error(const std::string& dir, const std::string& identity = "servo") {
  try {
    const auto files = tr::resolve_security({.dir = dir}, identity);
    tr::check_security_files(*files, static_cast<long long>(std::time(nullptr)));
  } catch (const tr::RuntimeError& e) {
    return e.what();
  }
  return "";
}

// A permissions document with one grant for the servo, valid [from, until].
std::string servo_permissions(const std::string& from, const std::string& until) {
  const std::string path = security_test::fresh_dir("servo_permissions.xml");
  std::ofstream(path) << "<?xml version=\"1.0\"?><dds><permissions><grant name=\"servo\">"
                         "<subject_name>CN=servo,O=tweezers</subject_name><validity><not_before>"
                      << from << "</not_before><not_after>" << until
                      << "</not_after></validity><allow_rule><domains><id>0</id></domains>"
                         "<publish><topics><topic>*</topic></topics></publish></allow_rule>"
                         "<default>DENY</default></grant></permissions></dds>\n";
  return path;
}

class BadSecurityFiles : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    legit_ = new std::string(security_test::fresh_dir("bad_legit"));
    security_test::make_security(*legit_);
  }
  static void TearDownTestSuite() { delete legit_; }
  // A copy of the deployment's directory to spoil.
  static std::string copy(const std::string& name) {
    const std::string dir = security_test::fresh_dir(name);
    fs::copy(*legit_, dir);
    return dir;
  }
  static std::string* legit_;
};
std::string* BadSecurityFiles::legit_ = nullptr;

}  // namespace

TEST_F(BadSecurityFiles, TheDeploymentsFilesPass) {
  for (const char* id : {"sim", "tracker", "servo", "monitor", "trials", "operator"}) {
    EXPECT_EQ(check_error(*legit_, id), "") << id;
  }
  EXPECT_EQ(tr::certificate_subject(*legit_ + "/servo.cert.pem"), "CN=servo,O=tweezers");
}

TEST_F(BadSecurityFiles, CertificateOfAnotherCa) {
  const std::string rogue = security_test::fresh_dir("bad_rogue");
  security_test::make_security(rogue, "--ca-name 'rogue CA'");
  const std::string dir = copy("bad_wrong_ca");
  for (const char* f : {"servo.cert.pem", "servo.key.pem"}) {
    fs::copy_file(rogue + "/" + f, dir + "/" + f, fs::copy_options::overwrite_existing);
  }
  const std::string e = check_error(dir);
  EXPECT_NE(e.find(dir + "/servo.cert.pem"), std::string::npos) << e;
  EXPECT_NE(e.find("does not verify against the identity CA"), std::string::npos) << e;
  // The documents of another permissions CA: the forged permissions of an intruder.
  const std::string forged = copy("bad_forged");
  fs::copy_file(rogue + "/permissions.p7s", forged + "/permissions.p7s",
                fs::copy_options::overwrite_existing);
  const std::string f = check_error(forged);
  EXPECT_NE(f.find(forged + "/permissions.p7s"), std::string::npos) << f;
  EXPECT_NE(f.find("is not signed by the permissions CA"), std::string::npos) << f;
}

TEST_F(BadSecurityFiles, KeyOfAnotherIdentityAndNotPem) {
  const std::string dir = copy("bad_key");
  fs::copy_file(dir + "/tracker.key.pem", dir + "/servo.key.pem",
                fs::copy_options::overwrite_existing);
  const std::string e = check_error(dir);
  EXPECT_NE(e.find(dir + "/servo.key.pem"), std::string::npos) << e;
  EXPECT_NE(e.find("is not the key of"), std::string::npos) << e;
  std::ofstream(dir + "/servo.cert.pem") << "not a certificate\n";
  const std::string c = check_error(dir);
  EXPECT_NE(c.find(dir + "/servo.cert.pem"), std::string::npos) << c;
  EXPECT_NE(c.find("is not a PEM certificate"), std::string::npos) << c;
}

TEST_F(BadSecurityFiles, UnsignedPermissions) {
  const std::string dir = copy("bad_unsigned");
  fs::copy_file(security_test::source_path("config/security/permissions.xml"),
                dir + "/permissions.p7s", fs::copy_options::overwrite_existing);
  const std::string e = check_error(dir);
  EXPECT_NE(e.find(dir + "/permissions.p7s"), std::string::npos) << e;
  EXPECT_NE(e.find("is not an S/MIME signed document"), std::string::npos) << e;
}

TEST_F(BadSecurityFiles, ExpiredAndNotYetValidPermissions) {
  const std::string expired = security_test::fresh_dir("bad_expired");
  security_test::make_security(
      expired, "--permissions " + servo_permissions("2020-01-01T00:00:00", "2021-01-01T00:00:00"));
  const std::string e = check_error(expired);
  EXPECT_NE(e.find(expired + "/permissions.p7s"), std::string::npos) << e;
  EXPECT_NE(e.find("grant 'servo' expired at 2021-01-01T00:00:00"), std::string::npos) << e;
  const std::string early = security_test::fresh_dir("bad_early");
  security_test::make_security(
      early, "--permissions " + servo_permissions("2090-01-01T00:00:00", "2091-01-01T00:00:00"));
  const std::string n = check_error(early);
  EXPECT_NE(n.find("is not valid before 2090-01-01T00:00:00"), std::string::npos) << n;
  // An identity the permissions have no grant for.
  const std::string dir = copy("bad_no_grant");
  fs::copy_file(expired + "/permissions.p7s", dir + "/permissions.p7s",
                fs::copy_options::overwrite_existing);
  fs::copy_file(expired + "/permissions_ca.pem", dir + "/permissions_ca.pem",
                fs::copy_options::overwrite_existing);
  fs::copy_file(expired + "/governance.p7s", dir + "/governance.p7s",
                fs::copy_options::overwrite_existing);
  const std::string g = check_error(dir, "tracker");
  EXPECT_NE(g.find("has no grant for subject 'CN=tracker,O=tweezers'"), std::string::npos) << g;
}

TEST_F(BadSecurityFiles, SignedGovernanceThatIsNotXml) {
  const std::string broken = security_test::fresh_dir("broken_governance.xml");
  std::ofstream(broken) << "<dds><domain_access_rules><domain_rule>\n</dds>\n";
  const std::string dir = security_test::fresh_dir("bad_xml");
  security_test::make_security(dir, "--governance " + broken);
  const std::string e = check_error(dir);
  EXPECT_NE(e.find(dir + "/governance.p7s"), std::string::npos) << e;
  EXPECT_NE(e.find("holds no well-formed XML"), std::string::npos) << e;
}

TEST_F(BadSecurityFiles, NodeRefusesWithTheFileInsteadOfAParticipant) {
  const std::string dir = copy("bad_node");
  fs::copy_file(security_test::source_path("config/security/governance.xml"),
                dir + "/governance.p7s", fs::copy_options::overwrite_existing);
  tweezers::common::Logger log("test_security");
  tr::NodeOptions o{.name = "servo", .domain_id = 0};
  o.qos_file = security_test::source_path("config/qos/tweezers.xml");
  o.security = {.dir = dir};
  try {
    tr::Node node(o, log);
    FAIL() << "a participant was made with an unsigned governance";
  } catch (const tr::RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find(dir + "/governance.p7s"), std::string::npos) << e.what();
  }
}
