// The model tools as scripts use them: JSON on stdout, exit codes, refusals on stderr.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "test_paths.hpp"

namespace {

struct Result {
  int status = -1;
  std::string out;
};

Result run(const std::string& tool, const std::string& args) {
  const std::string cmd = "cd '" + tweezers::model::test::source_path("") + "' && '" +
                          tweezers::test::bin_path(tool) + "' " + args + " 2>&1";
  Result r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
  const int raw = pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(ModelTool, JointsJsonListsTheActuatedOrderAndHash) {
  const Result r = run("tweezers-model", "joints --json");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(contains(r.out, "\"model_hash\":"));
  EXPECT_TRUE(contains(r.out, "\"index\":0,\"name\":\"slider\""));
  EXPECT_TRUE(contains(r.out, "\"index\":10,\"name\":\"thumb_right_flex2\""));
  EXPECT_TRUE(contains(r.out, "\"name\":\"tweezers_grip\""));
}

TEST(ModelTool, JacobianJsonHasThreeRowsOfElevenColumns) {
  const Result r = run("tweezers-model", "jacobian --link tweezers_tip --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto at = r.out.find("\"jacobian\":[[");
  ASSERT_NE(at, std::string::npos) << r.out;
  const auto end = r.out.find("]]", at);
  const std::string rows = r.out.substr(at, end - at);
  int commas = 0, brackets = 0;
  for (char c : rows) {
    commas += c == ',';
    brackets += c == '[';
  }
  EXPECT_EQ(brackets, 1 + 3);
  EXPECT_EQ(commas, 3 * 10 + 2);  // 10 commas per row of 11, 2 between rows
  EXPECT_TRUE(contains(r.out, "\"position\":["));
}

TEST(ModelTool, FkWithCameraReportsThePixel) {
  const Result r = run("tweezers-model", "fk --camera config/camera/camera.yaml --json");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(contains(r.out, "\"in_view\":true")) << r.out;
}

TEST(ModelTool, Refusals) {
  EXPECT_EQ(run("tweezers-model", "fk --q 1,2,3").status, 2);
  const Result bad_link = run("tweezers-model", "fk --link nowhere");
  EXPECT_EQ(bad_link.status, 1);
  EXPECT_TRUE(contains(bad_link.out, "no link named 'nowhere'")) << bad_link.out;
  EXPECT_EQ(run("tweezers-model", "dance").status, 2);
  const Result bad_urdf = run("tweezers-model", "joints --urdf /nonexistent.urdf");
  EXPECT_EQ(bad_urdf.status, 1);
  EXPECT_TRUE(contains(bad_urdf.out, "/nonexistent.urdf")) << bad_urdf.out;
  EXPECT_EQ(run("tweezers-model", "--help").status, 0);
}

TEST(FingerTool, ReportsTheStateForTheLoad) {
  const Result r = run("tweezers-finger",
                       "--shore-a 30 --radius 0.008 --thickness 0.003 --force 3 "
                       "--tangential-force 0.12 --moment 0.003 --json");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(contains(r.out, "\"contact_state\":\"soft_finger\"")) << r.out;
  // The default load is the tweezers' weight (about 3 N mm): 1 N holds it against slip
  // but lets it turn.
  const Result point = run("tweezers-finger", "--force 1 --json");
  EXPECT_TRUE(contains(point.out, "\"contact_state\":\"point\"")) << point.out;
  EXPECT_EQ(run("tweezers-finger", "--force 1 --moment 0.003").status, 2);
}

TEST(FingerTool, SweepShowsThePaperTrends) {
  const Result r = run("tweezers-finger", "--sweep --force 1 --json");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(contains(r.out, "\"softer_more_rotational_friction\":true"));
  EXPECT_TRUE(contains(r.out, "\"larger_more_rotational_friction\":true"));
  EXPECT_TRUE(contains(r.out, "\"thicker_more_rotational_friction\":true"));
}

TEST(FingerTool, RefusesWhatBreaksEq6) {
  const Result thick = run("tweezers-finger", "--radius 0.002 --thickness 0.003");
  EXPECT_EQ(thick.status, 1);
  EXPECT_TRUE(contains(thick.out, "Eq. 6")) << thick.out;
  const Result force = run("tweezers-finger", "--force 1000");
  EXPECT_EQ(force.status, 1);
  EXPECT_TRUE(contains(force.out, "Eq. 6")) << force.out;
  EXPECT_EQ(run("tweezers-finger", "--shore-a 30 --youngs-modulus 1e6").status, 2);
}

}  // namespace
