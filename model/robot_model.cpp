// RobotModel's queries by name and its limits check; loading it from a URDF is
// urdf_loader.cpp's job.
#include <string>

#include "model/model_error.hpp"
#include "model/robot_model.hpp"

namespace tweezers::model {

std::optional<LinkIndex> RobotModel::find_link(std::string_view link_name) const {
  for (std::size_t i = 0; i < links_.size(); ++i) {
    if (links_[i].name == link_name) return static_cast<LinkIndex>(i);
  }
  return std::nullopt;
}

LinkIndex RobotModel::link_index(std::string_view link_name) const {
  if (auto i = find_link(link_name)) return *i;
  throw ModelError(name_ + ": no link named '" + std::string(link_name) + "'");
}

std::optional<int> RobotModel::find_actuated(std::string_view joint) const {
  for (std::size_t i = 0; i < actuated_names_.size(); ++i) {
    if (actuated_names_[i] == joint) return static_cast<int>(i);
  }
  return std::nullopt;
}

bool RobotModel::within_limits(const Eigen::Ref<const Eigen::VectorXd>& q) const noexcept {
  if (q.size() != num_actuated()) return false;
  for (int i = 0; i < num_actuated(); ++i) {
    const auto& l = limits_[static_cast<std::size_t>(i)];
    if (!(q[i] >= l.lower && q[i] <= l.upper)) return false;
  }
  return true;
}

}  // namespace tweezers::model
