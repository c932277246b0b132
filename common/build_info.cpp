#include "common/build_info.hpp"

namespace tweezers::common {

std::string version_text(const std::string& program) {
  const BuildInfo& b = build_info();
  std::string text = program + " " + b.version + " (commit " + b.commit;
  if (b.dirty) text += ", dirty";
  text += "; Fast DDS " + b.fastdds_version + "; " + b.compiler;
  if (!b.build_type.empty()) text += " " + b.build_type;
  text += ")";
  return text;
}

}  // namespace tweezers::common
