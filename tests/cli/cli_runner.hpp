// Runs the `mnemo` binary (MNEMO_BINARY) in a fresh folder and captures what a user sees.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include "support/child.hpp"
#include "support/temp_folder.hpp"

namespace mnemo::testing {

struct CliRun {
  int exit_code = -1;
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) { return test_support::Child::slurp(p.string()); }

// A folder of its own for each test (tests/support/temp_folder.hpp); commands run inside it.
class CliTest : public test_support::TempFolder {
 protected:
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
  // A command still running after 10 minutes is killed (exit code 999).
  CliRun mnemo(const std::string& args) const {
    auto child = test_support::Child::shell(std::string("'" MNEMO_BINARY "' ").append(args), dir_.string(), (dir_ / ".stdout").string(),
                                            (dir_ / ".stderr").string());
    CliRun r;
    r.exit_code = child.wait(600);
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
};

}  // namespace mnemo::testing
