#pragma once
// Data files of the repository, found through TWEEZERS_SOURCE_DIR (set by
// tweezers_add_test) so the tests run from any working directory.
#include <cstdlib>
#include <string>
#include "tests/support/test_env.hpp"

namespace tweezers::model::test {

using tweezers::test::source_path;

}  // namespace tweezers::model::test
