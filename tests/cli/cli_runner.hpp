// Runs the `mnemo` binary (MNEMO_BINARY) in a fresh folder and captures what a user sees.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace mnemo::testing {

struct CliRun {
  int exit_code = -1;
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A folder of its own for each test, removed afterwards; commands run inside it.
class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("mnemo-cli-" + std::to_string(::getpid()) + "-" + info->test_suite_name() + "-" + info->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::filesystem::path path(const std::string& name) const { return dir_ / name; }
  void write(const std::string& name, const std::string& content) const {
    std::ofstream(path(name), std::ios::binary) << content;
  }
  std::string read(const std::string& name) const { return slurp(path(name)); }
  bool exists(const std::string& name) const { return std::filesystem::exists(path(name)); }
  // The files of the folder other than those the test wrote itself.
  std::size_t file_count() const {
    std::size_t n = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir_)) ++n;
    return n;
  }

  // `args` is a shell word list (the tests quote what needs quoting).
  CliRun mnemo(const std::string& args) const {
    std::string cmd = "cd '" + dir_.string() + "' && '" MNEMO_BINARY "' " + args + " > .stdout 2> .stderr";
    int status = std::system(cmd.c_str());
    CliRun r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(dir_ / ".stdout");
    r.err = slurp(dir_ / ".stderr");
    std::filesystem::remove(dir_ / ".stdout");
    std::filesystem::remove(dir_ / ".stderr");
    return r;
  }

  // The path of examples/<name>, quoted for the shell.
  static std::string example(const std::string& name) {
    std::string quoted = "'";  // appended piece by piece: GCC 12 misreads "'" + s as overlapping copies
    quoted += MNEMO_SOURCE_DIR;
    quoted += "/examples/";
    quoted += name;
    quoted += "'";
    return quoted;
  }

 private:
  std::filesystem::path dir_;
};

}  // namespace mnemo::testing
