#pragma once
// Why a path given as a file cannot be read as one, in the words an error message needs:
// a directory passed to --config or --image is not "no such file".
#include <filesystem>
#include <string>
#include <system_error>

namespace tweezers::common {

// "" when path is a regular file (or a link to one); else "no such file", "a directory,
// not a file" or "not a regular file".
inline std::string not_a_file_reason(const std::string& path) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (std::filesystem::is_regular_file(st)) return "";
  if (std::filesystem::is_directory(st)) return "a directory, not a file";
  if (ec || !std::filesystem::exists(st)) return "no such file";
  return "not a regular file";
}

}  // namespace tweezers::common
