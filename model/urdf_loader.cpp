// URDF -> RobotModel. urdfdom parses the elements, but it keeps joints in a name-sorted map
// (losing the document order that defines the actuated order) and lets through a link
// with two parents, a zero axis, lower > upper or negative limits. So the structure is
// read and checked first from the XML itself (tinyxml2), then urdfdom's joint and link
// data are checked one by one. Every refusal names the file and the joint or link.
#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include "model/fnv1a.hpp"
#include "model/model_error.hpp"
#include "model/robot_model.hpp"

namespace tweezers::model {

namespace {

// The limits table row of a joint already checked to have limits.
JointLimit limit_of(const std::string& name, const urdf::Joint& joint) {
  JointLimit limit;
  limit.name = name;
  limit.type = joint.type == urdf::Joint::PRISMATIC ? JointType::kPrismatic : JointType::kRevolute;
  limit.lower = joint.limits->lower;
  limit.upper = joint.limits->upper;
  limit.velocity = joint.limits->velocity;
  limit.effort = joint.limits->effort;
  return limit;
}

struct XmlJoint {
  std::string name;
  std::string type;
  std::string parent;
  std::string child;
  int line = 0;
};

// Collects urdfdom's error messages, which it only ever writes through console_bridge.
class CaptureHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      if (!text_.empty()) text_ += "; ";
      text_ += text;
    }
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

// console_bridge's handler and level are process-wide: parsing is serialised and both are
// restored, so a model loaded at start-up leaves the process's logging as it found it.
urdf::ModelInterfaceSharedPtr parse_with_urdfdom(const std::string& xml, std::string& errors) {
  static std::mutex mutex;
  std::lock_guard lock(mutex);
  CaptureHandler handler;
  const auto previous_level = console_bridge::getLogLevel();
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_ERROR);
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr result = urdf::parseURDF(xml);
  console_bridge::restorePreviousOutputHandler();
  console_bridge::setLogLevel(previous_level);
  errors = handler.text();
  return result;
}

std::string attribute(const tinyxml2::XMLElement* element, const char* name) {
  const char* value = element->Attribute(name);
  return value == nullptr ? std::string() : std::string(value);
}

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return t;
}

bool finite(double v) {
  return std::isfinite(v);
}

}  // namespace

std::vector<PassiveJointSpec> default_passive_joints() {
  return {{"tweezers_grip", PassiveSource::kGripAngle, 1.0},
          {"tweezers_jaw_left", PassiveSource::kJawOpening, 0.5},
          {"tweezers_jaw_right", PassiveSource::kJawOpening, 0.5}};
}

class UrdfLoader {
 public:
  UrdfLoader(const std::string& xml, const std::string& name, const ModelOptions& options)
      : xml_(xml), name_(name), options_(options) {}

  RobotModel load() {
    read_structure();
    check_structure();
    std::string errors;
    const auto urdf = parse_with_urdfdom(xml_, errors);
    if (!urdf) fail("urdfdom refused it: " + (errors.empty() ? "no reason given" : errors));
    RobotModel model;
    model.name_ = urdf->getName();
    model.passive_ = options_.passive;
    build_links(*urdf, model);
    model.hash_ = joint_names_hash(model.actuated_names_);
    return model;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw ModelError(name_ + ": " + what); }
  [[noreturn]] void fail_joint(const XmlJoint& j, const std::string& what) const {
    fail("joint '" + j.name + "' (line " + std::to_string(j.line) + "): " + what);
  }

  void read_structure() {
    tinyxml2::XMLDocument doc;
    if (doc.Parse(xml_.c_str(), xml_.size()) != tinyxml2::XML_SUCCESS) {
      fail(std::string("not well-formed XML: ") + doc.ErrorStr());
    }
    const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
    if (robot == nullptr) fail("no <robot> element");
    for (auto* e = robot->FirstChildElement("link"); e; e = e->NextSiblingElement("link")) {
      const std::string link = attribute(e, "name");
      if (link.empty())
        fail("a <link> without a name (line " + std::to_string(e->GetLineNum()) + ")");
      if (!links_.insert(link).second) fail("link '" + link + "' is defined twice");
    }
    for (auto* e = robot->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) {
      XmlJoint j;
      j.name = attribute(e, "name");
      j.type = attribute(e, "type");
      j.line = e->GetLineNum();
      if (j.name.empty()) fail("a <joint> without a name (line " + std::to_string(j.line) + ")");
      const auto* parent = e->FirstChildElement("parent");
      const auto* child = e->FirstChildElement("child");
      if (parent == nullptr || attribute(parent, "link").empty())
        fail_joint(j, "no <parent link=...>");
      if (child == nullptr || attribute(child, "link").empty())
        fail_joint(j, "no <child link=...>");
      j.parent = attribute(parent, "link");
      j.child = attribute(child, "link");
      for (const auto& other : joints_) {
        if (other.name == j.name) fail_joint(j, "defined twice");
      }
      joints_.push_back(j);
    }
    if (links_.empty()) fail("no links");
  }

  void check_structure() {
    std::map<std::string, const XmlJoint*> parent_joint;  // child link -> its joint
    for (const auto& j : joints_) {
      if (!links_.count(j.parent)) fail_joint(j, "parent link '" + j.parent + "' is not defined");
      if (!links_.count(j.child)) fail_joint(j, "child link '" + j.child + "' is not defined");
      if (j.parent == j.child) fail_joint(j, "link '" + j.child + "' is its own parent (a cycle)");
      const auto [it, inserted] = parent_joint.emplace(j.child, &j);
      if (!inserted) {
        fail_joint(j, "link '" + j.child + "' is already the child of joint '" + it->second->name +
                          "': a link has one parent (two parents close a cycle)");
      }
    }
    for (const auto& start : links_) {
      std::vector<std::string> path{start};
      std::string link = start;
      while (parent_joint.count(link)) {
        const XmlJoint* j = parent_joint.at(link);
        link = j->parent;
        if (link == start) {
          std::string cycle;
          for (const auto& l : path) cycle += l + " <- ";
          fail_joint(*j, "closes a cycle: " + cycle + start);
        }
        path.push_back(link);
        if (path.size() > links_.size() + 1)
          break;  // a cycle not through start: found from its own links
      }
    }
    std::vector<std::string> roots;
    for (const auto& l : links_) {
      if (!parent_joint.count(l)) roots.push_back(l);
    }
    if (roots.size() != 1) {
      std::string list;
      for (const auto& r : roots) list += (list.empty() ? "" : ", ") + r;
      fail("expected one root link (a link no joint leads to), found " +
           std::to_string(roots.size()) + (list.empty() ? "" : ": " + list));
    }
    root_ = roots.front();
  }

  const PassiveJointSpec* passive_spec(const std::string& joint) const {
    for (const auto& p : options_.passive) {
      if (p.joint == joint) return &p;
    }
    return nullptr;
  }

  void check_joint(const XmlJoint& xj, const urdf::Joint& j, bool passive) const {
    switch (j.type) {
      case urdf::Joint::FIXED:
        if (passive) fail_joint(xj, "listed as passive but it is fixed");
        return;
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::PRISMATIC:
        break;
      case urdf::Joint::CONTINUOUS:
        fail_joint(xj,
                   "type continuous is not supported: every joint here needs position limits "
                   "(use revolute with <limit lower upper>)");
      default:
        fail_joint(xj, "type '" + xj.type + "' is not supported (fixed, revolute, prismatic only)");
    }
    if (j.mimic) fail_joint(xj, "<mimic> is not supported (passive joints take PassiveState)");
    if (!j.limits) fail_joint(xj, "no <limit>");
    const auto& l = *j.limits;
    if (!finite(l.lower) || !finite(l.upper) || !finite(l.velocity) || !finite(l.effort)) {
      fail_joint(xj, "a limit is not a finite number");
    }
    if (l.lower > l.upper) {
      fail_joint(xj, "lower limit " + std::to_string(l.lower) + " is above upper limit " +
                         std::to_string(l.upper));
    }
    if (l.velocity < 0.0) fail_joint(xj, "negative velocity limit " + std::to_string(l.velocity));
    if (l.effort < 0.0) fail_joint(xj, "negative effort limit " + std::to_string(l.effort));
    if (!passive && l.velocity == 0.0) fail_joint(xj, "velocity limit 0: the joint could not move");
    const double norm = std::sqrt(j.axis.x * j.axis.x + j.axis.y * j.axis.y + j.axis.z * j.axis.z);
    if (!(norm > 1e-9) || !finite(norm)) fail_joint(xj, "zero (or missing) <axis xyz>");
  }

  static void read_link_data(const urdf::Link& ul, Link& link) {
    if (ul.inertial) {
      link.inertial.mass = ul.inertial->mass;
      const Eigen::Isometry3d o = to_isometry(ul.inertial->origin);
      link.inertial.com = o.translation();
      Eigen::Matrix3d i;
      i << ul.inertial->ixx, ul.inertial->ixy, ul.inertial->ixz, ul.inertial->ixy, ul.inertial->iyy,
          ul.inertial->iyz, ul.inertial->ixz, ul.inertial->iyz, ul.inertial->izz;
      link.inertial.inertia = o.linear() * i * o.linear().transpose();
    }
    for (const auto& visual : ul.visual_array) {
      if (!visual || !visual->geometry) continue;
      VisualShape shape;
      shape.origin = to_isometry(visual->origin);
      switch (visual->geometry->type) {
        case urdf::Geometry::SPHERE: {
          const auto& s = static_cast<const urdf::Sphere&>(*visual->geometry);
          shape.kind = VisualShape::Kind::kSphere;
          shape.size = Eigen::Vector3d(s.radius, 0.0, 0.0);
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& c = static_cast<const urdf::Cylinder&>(*visual->geometry);
          shape.kind = VisualShape::Kind::kCylinder;
          shape.size = Eigen::Vector3d(c.radius, c.length, 0.0);
          break;
        }
        case urdf::Geometry::BOX: {
          const auto& b = static_cast<const urdf::Box&>(*visual->geometry);
          shape.kind = VisualShape::Kind::kBox;
          shape.size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
          break;
        }
        default:
          continue;  // meshes: not rendered by this project
      }
      link.visuals.push_back(shape);
    }
  }

  void check_link_data(const Link& link) const {
    const auto fail_link = [&](const std::string& what) {
      fail("link '" + link.name + "': " + what);
    };
    const Inertial& in = link.inertial;
    if (!std::isfinite(in.mass) || in.mass < 0.0) fail_link("mass must be finite and >= 0");
    if (!in.com.allFinite() || !in.inertia.allFinite()) fail_link("<inertial> is not finite");
    if (in.inertia.diagonal().minCoeff() < 0.0) fail_link("negative moment of inertia");
    for (const auto& v : link.visuals) {
      if (!v.origin.matrix().allFinite() || !v.size.allFinite() || v.size.minCoeff() < 0.0) {
        fail_link("a <visual> has a negative or non-finite size or origin");
      }
    }
  }

  void build_links(const urdf::ModelInterface& urdf, RobotModel& model) const {
    // Actuated order = document order of the movable, non-passive joints.
    std::map<std::string, int> actuated_index;
    std::set<std::string> passive_found;
    for (const auto& xj : joints_) {
      const auto uj = urdf.getJoint(xj.name);
      if (!uj) fail_joint(xj, "not found by urdfdom");
      const PassiveJointSpec* spec = passive_spec(xj.name);
      check_joint(xj, *uj, spec != nullptr);
      if (spec != nullptr) {
        passive_found.insert(xj.name);
        continue;
      }
      if (uj->type == urdf::Joint::FIXED) continue;
      actuated_index[xj.name] = static_cast<int>(model.actuated_names_.size());
      model.actuated_names_.push_back(xj.name);
      model.limits_.push_back(limit_of(xj.name, *uj));
    }
    for (const auto& p : options_.passive) {
      if (!passive_found.count(p.joint)) fail("passive joint '" + p.joint + "' is not in the URDF");
      if (!finite(p.scale)) fail("passive joint '" + p.joint + "': scale is not finite");
      const auto uj = urdf.getJoint(p.joint);
      model.passive_limits_.push_back(limit_of(p.joint, *uj));
    }

    // Depth-first from the root, children in document order: parents precede children.
    std::map<std::string, std::vector<const XmlJoint*>> children;
    for (const auto& xj : joints_) children[xj.parent].push_back(&xj);
    std::vector<std::pair<std::string, const XmlJoint*>> stack{{root_, nullptr}};
    std::map<std::string, LinkIndex> index;
    while (!stack.empty()) {
      const auto [link_name, xj] = stack.back();
      stack.pop_back();
      Link link;
      link.name = link_name;
      const auto ul = urdf.getLink(link_name);
      if (!ul) fail("link '" + link_name + "' not found by urdfdom");
      read_link_data(*ul, link);
      check_link_data(link);
      if (xj != nullptr) {
        const auto uj = urdf.getJoint(xj->name);
        link.parent = index.at(xj->parent);
        link.joint = xj->name;
        link.origin = to_isometry(uj->parent_to_joint_origin_transform);
        if (!link.origin.matrix().allFinite()) fail_joint(*xj, "<origin> is not finite");
        if (uj->type != urdf::Joint::FIXED) {
          link.joint_type =
              uj->type == urdf::Joint::PRISMATIC ? JointType::kPrismatic : JointType::kRevolute;
          link.axis = Eigen::Vector3d(uj->axis.x, uj->axis.y, uj->axis.z).normalized();
          if (const PassiveJointSpec* spec = passive_spec(xj->name)) {
            link.passive_index = static_cast<int>(spec - options_.passive.data());
            link.passive_source = spec->source;
            link.passive_scale = spec->scale;
          } else {
            link.actuated_index = actuated_index.at(xj->name);
          }
        }
      }
      index[link_name] = static_cast<LinkIndex>(model.links_.size());
      model.links_.push_back(std::move(link));
      const auto& kids = children[link_name];
      for (auto it = kids.rbegin(); it != kids.rend(); ++it) stack.emplace_back((*it)->child, *it);
    }
  }

  const std::string& xml_;
  const std::string& name_;
  const ModelOptions& options_;
  std::set<std::string> links_;
  std::vector<XmlJoint> joints_;
  std::string root_;
};

RobotModel RobotModel::from_urdf_string(const std::string& xml, const std::string& name,
                                        const ModelOptions& options) {
  return UrdfLoader(xml, name, options).load();
}

RobotModel RobotModel::from_urdf_file(const std::string& path, const ModelOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelError(path + ": cannot open the URDF file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ModelError(path + ": cannot read the URDF file");
  return from_urdf_string(text.str(), path, options);
}

}  // namespace tweezers::model
