#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "common/config.hpp"

using tweezers::common::ConfigError;
using tweezers::common::ConfigMap;

namespace {

std::string error_of(const std::string& text, const std::function<void(const ConfigMap&)>& read) {
  try {
    const ConfigMap m = ConfigMap::load_string(text, "svc.yaml");
    read(m);
    m.finish();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Config, ReadsTypedValues) {
  const ConfigMap m = ConfigMap::load_string(
      "gain: 2.5\nrate_hz: 500\nname: x\non: true\n"
      "v: [1, 2, 3]\nsub:\n  k: 4\n",
      "svc.yaml");
  EXPECT_DOUBLE_EQ(m.number("gain", {.min = 0.0}), 2.5);
  EXPECT_EQ(m.integer("rate_hz"), 500);
  EXPECT_EQ(m.string("name"), "x");
  EXPECT_TRUE(m.boolean("on"));
  EXPECT_EQ(m.numbers("v", 3), (std::vector<double>{1, 2, 3}));
  EXPECT_DOUBLE_EQ(m.map("sub").number("k"), 4.0);
  EXPECT_DOUBLE_EQ(m.number_or("absent", 7.0), 7.0);
  EXPECT_NO_THROW(m.finish());
}

TEST(Config, MissingKeyNamesFileLineAndKey) {
  const std::string e = error_of("a: 1\n", [](const ConfigMap& m) { m.number("gain"); });
  EXPECT_NE(e.find("svc.yaml:1"), std::string::npos) << e;
  EXPECT_NE(e.find("'gain'"), std::string::npos) << e;
  EXPECT_NE(e.find("missing"), std::string::npos) << e;
}

TEST(Config, WrongTypeNamesLine) {
  const std::string e = error_of("a: 1\ngain: fast\n", [](const ConfigMap& m) {
    m.number("a");
    m.number("gain");
  });
  EXPECT_NE(e.find("svc.yaml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("'gain'"), std::string::npos) << e;
  EXPECT_NE(e.find("'fast'"), std::string::npos) << e;
}

TEST(Config, OutOfRangeNamesRange) {
  const std::string e = error_of("x: 0\ngain: -3\n", [](const ConfigMap& m) {
    m.number("x");
    m.number("gain", {.min = 0.0, .min_exclusive = true});
  });
  EXPECT_NE(e.find("svc.yaml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("out of range"), std::string::npos) << e;
}

TEST(Config, UnknownKeyRefused) {
  const std::string e =
      error_of("gain: 1\ngian: 2\n", [](const ConfigMap& m) { m.number("gain"); });
  EXPECT_NE(e.find("svc.yaml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("'gian'"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
}

TEST(Config, UnknownNestedKeyRefusedWithPath) {
  const std::string e =
      error_of("sub:\n  k: 1\n  typo: 2\n", [](const ConfigMap& m) { m.map("sub").number("k"); });
  EXPECT_NE(e.find("svc.yaml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("'sub.typo'"), std::string::npos) << e;
}

TEST(Config, SyntaxErrorNamesLine) {
  const std::string e = error_of("a: 1\nb: [1, 2\n", [](const ConfigMap&) {});
  EXPECT_NE(e.find("svc.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("syntax"), std::string::npos) << e;
}

TEST(Config, FileErrorsNameTheFile) {
  EXPECT_THROW(ConfigMap::load_file("/nonexistent/x.yaml"), ConfigError);
  const std::string path = ::testing::TempDir() + "bad_config.yaml";
  {
    std::ofstream f(path);
    f << "rate_hz: 500\nmode: sideways\n";
  }
  try {
    const ConfigMap m = ConfigMap::load_file(path);
    m.integer("rate_hz");
    m.choice("mode", {"lockstep", "realtime"});
    FAIL() << "accepted a bad choice";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path + ":2"), std::string::npos) << msg;
    EXPECT_NE(msg.find("lockstep"), std::string::npos) << msg;
  }
  std::remove(path.c_str());
}

TEST(Config, DuplicateKeyIsRefusedNamingBothLines) {
  const std::string e = error_of("law:\n  gain: 45\n  gain: -1\n",
                                 [](const ConfigMap& m) { m.map("law").number("gain"); });
  EXPECT_NE(e.find("svc.yaml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("'law.gain' appears twice (first at line 2)"), std::string::npos) << e;
  const std::string top = error_of("rate_hz: 1\nrate_hz: 2\n", [](const ConfigMap&) {});
  EXPECT_NE(top.find("svc.yaml:2: key 'rate_hz' appears twice"), std::string::npos) << top;
  const std::string listed =
      error_of("processes:\n  - name: a\n    name: b\n", [](const ConfigMap&) {});
  EXPECT_NE(listed.find("'processes[0].name' appears twice"), std::string::npos) << listed;
  // The same key in two maps is not a duplicate.
  EXPECT_EQ(error_of("a:\n  x: 1\nb:\n  x: 2\n",
                     [](const ConfigMap& m) {
                       m.map("a").number("x");
                       m.map("b").number("x");
                     }),
            "");
}

TEST(Config, SelfReferentialAliasAndDeepNestingAreRefused) {
  // yaml-cpp makes "&a [*a]" a list containing itself; the duplicate-key walk must stop.
  const std::string cycle = error_of("rate_hz: 1\nx: &a [*a]\n", [](const ConfigMap&) {});
  EXPECT_NE(cycle.find("svc.yaml:2"), std::string::npos) << cycle;
  EXPECT_NE(cycle.find("'x[0]' refers back to 'x', which contains it"), std::string::npos) << cycle;
  const std::string map_cycle = error_of("m: &m\n  k: *m\n", [](const ConfigMap&) {});
  EXPECT_NE(map_cycle.find("'m.k' refers back to 'm'"), std::string::npos) << map_cycle;
  // The same anchor used twice is not a cycle, and its keys are still checked.
  EXPECT_NO_THROW(ConfigMap::load_string("a: &a {x: 1}\nb: *a\nc: [*a, *a]\n", "svc.yaml"));
  const std::string shared_dup = error_of("a: &a {x: 1, x: 2}\nb: *a\n", [](const ConfigMap&) {});
  EXPECT_NE(shared_dup.find("'a.x' appears twice"), std::string::npos) << shared_dup;
  // 100 nested lists: refused with the limit and the line, not a stack overflow.
  const std::string deep = error_of("d: " + std::string(100, '[') + std::string(100, ']') + "\n",
                                    [](const ConfigMap&) {});
  EXPECT_NE(deep.find("svc.yaml:1"), std::string::npos) << deep;
  EXPECT_NE(deep.find("nesting deeper than 64 at line 1"), std::string::npos) << deep;
  // 60 levels are fine.
  EXPECT_NO_THROW(ConfigMap::load_string("d: " + std::string(60, '[') + std::string(60, ']') + "\n",
                                         "svc.yaml"));
}

TEST(Config, ADirectoryIsNotReportedAsAMissingFile) {
  const std::string dir = ::testing::TempDir();
  try {
    ConfigMap::load_file(dir);
    FAIL() << "a directory loaded as a configuration";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("a directory, not a file"), std::string::npos) << msg;
    EXPECT_EQ(msg.find("no such file"), std::string::npos) << msg;
  }
  try {
    ConfigMap::load_file("/nonexistent/x.yaml");
    FAIL() << "a missing file loaded";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("no such file"), std::string::npos) << e.what();
  }
}
