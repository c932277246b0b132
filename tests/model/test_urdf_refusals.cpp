// Every refusal of RobotModel's loader, on small bad URDFs: each must name the joint (or
// link) and the reason, not just fail.
#include <gtest/gtest.h>

#include <string>

#include "model/model_error.hpp"
#include "model/robot_model.hpp"

namespace tweezers::model {
namespace {

// A two-link robot whose one joint is given by the caller.
std::string robot(const std::string& extra_links, const std::string& joints) {
  return "<robot name=\"r\"><link name=\"base\"/><link name=\"arm\"/>" + extra_links + joints +
         "</robot>";
}

std::string revolute(
    const std::string& name, const std::string& parent, const std::string& child,
    const std::string& axis = "0 0 1",
    const std::string& limit = "lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"1\"") {
  return "<joint name=\"" + name + "\" type=\"revolute\"><parent link=\"" + parent +
         "\"/><child link=\"" + child + "\"/><axis xyz=\"" + axis + "\"/>" +
         (limit.empty() ? "" : "<limit " + limit + "/>") + "</joint>";
}

const ModelOptions kNoPassive{.passive = {}};

// The loader's message for xml, or "" when it loads.
std::string refusal(const std::string& xml, const ModelOptions& options = kNoPassive) {
  try {
    RobotModel::from_urdf_string(xml, "bad.urdf", options);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

TEST(UrdfRefusals, AGoodRobotLoads) {
  const auto m =
      RobotModel::from_urdf_string(robot("", revolute("j", "base", "arm")), "ok.urdf", kNoPassive);
  EXPECT_EQ(m.num_actuated(), 1);
  EXPECT_EQ(m.num_links(), 2);
}

TEST(UrdfRefusals, MissingChildLink) {
  const auto msg = refusal(robot("", revolute("j", "base", "ghost")));
  EXPECT_NE(msg.find("bad.urdf"), std::string::npos) << msg;
  EXPECT_NE(msg.find("joint 'j'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("child link 'ghost' is not defined"), std::string::npos) << msg;
}

TEST(UrdfRefusals, MissingParentLink) {
  const auto msg = refusal(robot("", revolute("j", "ghost", "arm")));
  EXPECT_NE(msg.find("parent link 'ghost' is not defined"), std::string::npos) << msg;
}

TEST(UrdfRefusals, CycleWithoutRoot) {
  const auto msg =
      refusal(robot("", revolute("j1", "base", "arm") + revolute("j2", "arm", "base")));
  EXPECT_NE(msg.find("cycle"), std::string::npos) << msg;
}

TEST(UrdfRefusals, CycleBelowARootThatUrdfdomAccepts) {
  // urdfdom loads this (its child map keeps one parent per link); we must not.
  const auto msg = refusal(robot(
      "<link name=\"c\"/>",
      revolute("j0", "base", "arm") + revolute("j1", "arm", "c") + revolute("j2", "c", "arm")));
  EXPECT_NE(msg.find("joint 'j2'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("already the child of joint 'j0'"), std::string::npos) << msg;
}

TEST(UrdfRefusals, SelfLoop) {
  const auto msg = refusal(robot("", revolute("j", "arm", "arm")));
  EXPECT_NE(msg.find("its own parent"), std::string::npos) << msg;
}

TEST(UrdfRefusals, JointWithoutLimits) {
  const auto msg = refusal(robot("", revolute("j", "base", "arm", "0 0 1", "")));
  EXPECT_NE(msg.find("[j]"), std::string::npos) << msg;  // urdfdom's own wording
  EXPECT_NE(msg.find("does not specify limits"), std::string::npos) << msg;
}

TEST(UrdfRefusals, LowerAboveUpper) {
  const auto msg =
      refusal(robot("", revolute("j", "base", "arm", "0 0 1",
                                 "lower=\"1\" upper=\"-1\" velocity=\"1\" effort=\"1\"")));
  EXPECT_NE(msg.find("joint 'j'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("above upper limit"), std::string::npos) << msg;
}

TEST(UrdfRefusals, NegativeVelocityLimit) {
  const auto msg =
      refusal(robot("", revolute("j", "base", "arm", "0 0 1",
                                 "lower=\"-1\" upper=\"1\" velocity=\"-2\" effort=\"1\"")));
  EXPECT_NE(msg.find("joint 'j'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("negative velocity limit"), std::string::npos) << msg;
}

TEST(UrdfRefusals, NegativeEffortLimit) {
  const auto msg =
      refusal(robot("", revolute("j", "base", "arm", "0 0 1",
                                 "lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"-3\"")));
  EXPECT_NE(msg.find("negative effort limit"), std::string::npos) << msg;
}

TEST(UrdfRefusals, ZeroVelocityOnAnActuatedJoint) {
  const auto msg =
      refusal(robot("", revolute("j", "base", "arm", "0 0 1",
                                 "lower=\"-1\" upper=\"1\" velocity=\"0\" effort=\"1\"")));
  EXPECT_NE(msg.find("velocity limit 0"), std::string::npos) << msg;
}

TEST(UrdfRefusals, ZeroAxis) {
  const auto msg = refusal(robot("", revolute("j", "base", "arm", "0 0 0")));
  EXPECT_NE(msg.find("joint 'j'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("zero"), std::string::npos) << msg;
}

TEST(UrdfRefusals, ANonUnitAxisIsNormalised) {
  const auto m = RobotModel::from_urdf_string(robot("", revolute("j", "base", "arm", "0 0 2")),
                                              "ok.urdf", kNoPassive);
  EXPECT_DOUBLE_EQ(m.link(1).axis.norm(), 1.0);
}

TEST(UrdfRefusals, ContinuousJoint) {
  const auto msg = refusal(robot("",
                                 "<joint name=\"spin\" type=\"continuous\"><parent link=\"base\"/>"
                                 "<child link=\"arm\"/><axis xyz=\"0 0 1\"/></joint>"));
  EXPECT_NE(msg.find("joint 'spin'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("continuous is not supported"), std::string::npos) << msg;
}

TEST(UrdfRefusals, FloatingJoint) {
  const auto msg = refusal(robot("",
                                 "<joint name=\"f\" type=\"floating\"><parent link=\"base\"/>"
                                 "<child link=\"arm\"/></joint>"));
  EXPECT_NE(msg.find("joint 'f'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("not supported"), std::string::npos) << msg;
}

TEST(UrdfRefusals, TwoRoots) {
  const auto msg = refusal(robot("<link name=\"loose\"/>", revolute("j", "base", "arm")));
  EXPECT_NE(msg.find("one root"), std::string::npos) << msg;
  EXPECT_NE(msg.find("loose"), std::string::npos) << msg;
}

TEST(UrdfRefusals, DuplicateJoint) {
  const auto msg = refusal(
      robot("<link name=\"c\"/>", revolute("j", "base", "arm") + revolute("j", "arm", "c")));
  EXPECT_NE(msg.find("defined twice"), std::string::npos) << msg;
}

TEST(UrdfRefusals, DuplicateLink) {
  const auto msg = refusal(robot("<link name=\"arm\"/>", revolute("j", "base", "arm")));
  EXPECT_NE(msg.find("link 'arm' is defined twice"), std::string::npos) << msg;
}

TEST(UrdfRefusals, NotXml) {
  const auto msg = refusal("<robot name=\"r\"><link name=\"a\">");
  EXPECT_NE(msg.find("not well-formed XML"), std::string::npos) << msg;
}

TEST(UrdfRefusals, NoRobotElement) {
  const auto msg = refusal("<robbot/>");
  EXPECT_NE(msg.find("no <robot>"), std::string::npos) << msg;
}

TEST(UrdfRefusals, PassiveJointMissing) {
  const ModelOptions options{.passive = {{"grip", PassiveSource::kGripAngle, 1.0}}};
  const auto msg = refusal(robot("", revolute("j", "base", "arm")), options);
  EXPECT_NE(msg.find("passive joint 'grip' is not in the URDF"), std::string::npos) << msg;
}

TEST(UrdfRefusals, PassiveJointFixed) {
  const ModelOptions options{.passive = {{"j", PassiveSource::kGripAngle, 1.0}}};
  const auto msg = refusal(robot("",
                                 "<joint name=\"j\" type=\"fixed\"><parent link=\"base\"/>"
                                 "<child link=\"arm\"/></joint>"),
                           options);
  EXPECT_NE(msg.find("listed as passive but it is fixed"), std::string::npos) << msg;
}

TEST(UrdfRefusals, NonFiniteOrigin) {
  const auto msg = refusal(robot("",
                                 "<joint name=\"j\" type=\"fixed\"><parent link=\"base\"/>"
                                 "<child link=\"arm\"/><origin xyz=\"nan 0 0\"/></joint>"));
  // urdfdom's own wording names the joint as [j].
  EXPECT_NE(msg.find("[j]"), std::string::npos) << msg;
  EXPECT_NE(msg.find("origin"), std::string::npos) << msg;
}

TEST(UrdfRefusals, NegativeMass) {
  const auto msg = refusal(
      "<robot name=\"r\"><link name=\"base\"/><link name=\"arm\"><inertial><mass value=\"-1\"/>"
      "<inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>" +
      revolute("j", "base", "arm") + "</robot>");
  EXPECT_NE(msg.find("arm"), std::string::npos) << msg;
  EXPECT_NE(msg.find("mass"), std::string::npos) << msg;
}

TEST(UrdfRefusals, UnreadableFile) {
  try {
    RobotModel::from_urdf_file("/nonexistent/robot.urdf");
    FAIL() << "loaded a missing file";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.urdf: cannot open"),
              std::string::npos);
  }
}

TEST(UrdfRefusals, PassiveJointsAreNotActuated) {
  const ModelOptions options{.passive = {{"j", PassiveSource::kJawOpening, 0.5}}};
  const auto m =
      RobotModel::from_urdf_string(robot("", revolute("j", "base", "arm")), "ok.urdf", options);
  EXPECT_EQ(m.num_actuated(), 0);
  EXPECT_EQ(m.link(1).passive_index, 0);
}

}  // namespace
}  // namespace tweezers::model
