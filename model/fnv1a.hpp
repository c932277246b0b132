#pragma once
// FNV-1a, 32 bit: the model_hash that every JointState/JointCommand and the UDP protocol
// carry, so a node fed a different joint order refuses it instead of moving the wrong
// joint (docs/frames.md).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace tweezers::model {

constexpr std::uint32_t fnv1a_32(std::string_view text) noexcept {
  std::uint32_t hash = 2166136261u;
  for (char c : text) {
    hash ^= static_cast<std::uint8_t>(c);
    hash *= 16777619u;
  }
  return hash;
}

// FNV-1a of the names joined by ','.
inline std::uint32_t joint_names_hash(const std::vector<std::string>& names) {
  std::string joined;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i != 0) joined += ',';
    joined += names[i];
  }
  return fnv1a_32(joined);
}

}  // namespace tweezers::model
