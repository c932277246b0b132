#pragma once
// A test's own temporary directory, removed with everything in it when the test ends, and
// the configuration files a test writes into it. The name carries the process id, the
// test's name and a per-process count, so tests of one binary, or two binaries run at
// once, never share one.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace tweezers::test {

class TempDir {
 public:
  // prefix names what the directory is for: it shows in a left-over directory's name.
  explicit TempDir(const std::string& prefix = "tweezers") {
    static std::atomic<int> made{0};
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = prefix + "_" + std::to_string(::getpid()) + "_" + std::to_string(made++);
    if (info != nullptr) name += std::string("_") + info->name();
    for (char& c : name) {
      if (c == '/') c = '_';  // a parameterised test's name holds '/'
    }
    path_ = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::string str() const { return path_.string(); }
  // The path of name inside the directory (not created).
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  // Writes text to name inside the directory (a configuration file, a script) and returns
  // its path; throws when it cannot be written, so a test never reads a missing file.
  std::string write(const std::string& name, const std::string& text) const {
    const std::string p = file(name);
    std::ofstream out(p, std::ios::binary);
    out << text;
    if (!out.flush()) throw std::runtime_error("cannot write " + p);
    return p;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace tweezers::test
