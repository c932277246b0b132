#pragma once
// The one exception type of model/: a URDF, camera or tool parameter that cannot be
// used. The message names what was wrong and where (file, joint, link or key), so a
// tool can print it as is and exit non-zero.
#include <stdexcept>

namespace tweezers::model {

class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace tweezers::model
