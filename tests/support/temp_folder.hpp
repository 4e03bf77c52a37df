// The one temporary folder of the tests: TempDir, a folder of its own under the system's temporary
// folder, created empty and removed with the object (named by a prefix, the process, the running
// test and a counter, so that tests run at once never share one); TempFolder, the fixture that
// gives each test of a suite its own.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace mnemo::test_support {

class TempDir {
 public:
  explicit TempDir(const std::string& prefix = "mnemo") {
    static int counter = 0;
    // Appended piece by piece: GCC 12 misreads "-" + s as overlapping copies (-Werror=restrict).
    std::string name = prefix;
    name += '-';
    name += std::to_string(::getpid());
    if (const auto* info = ::testing::UnitTest::GetInstance()->current_test_info()) {
      name += '-';
      name += info->test_suite_name();
      name += '-';
      name += info->name();
    }
    name += '-';
    name += std::to_string(counter++);
    dir_ = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  ~TempDir() {
    std::error_code ec;
    if (!kept_) std::filesystem::remove_all(dir_, ec);
  }
  // Leaves the folder in place, to be looked at (a failed test's files).
  void keep() { kept_ = true; }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& dir() const { return dir_; }
  std::filesystem::path operator/(const std::string& name) const { return dir_ / name; }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  // Writes `text` into the folder's file `name`; its path.
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return path(name);
  }

 private:
  std::filesystem::path dir_;
  bool kept_ = false;
};

// A folder of its own for each test, created before and removed after, for tests that write input.
class TempFolder : public ::testing::Test {
 protected:
  std::string path(const std::string& name) const { return temp_.path(name); }
  std::string write(const std::string& name, const std::string& text) const { return temp_.write(name, text); }

  TempDir temp_{"mnemo"};
  const std::filesystem::path& dir_ = temp_.dir();
};

}  // namespace mnemo::test_support
