// Writes small .spec tasks beside a copy of the restaurant map, for the pipeline and CLI tests.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "english/compile.hpp"
#include "support/temp_folder.hpp"

namespace mnemo::english::testing {

inline std::string restaurant_dir() { return std::string(MNEMO_SOURCE_DIR) + "/examples/restaurant"; }

class TaskDir {
 public:
  TaskDir() { std::filesystem::copy_file(restaurant_dir() + "/restaurant.regions", temp_ / "restaurant.regions"); }
  std::string path(const std::string& name) const { return temp_.path(name); }

  // A restaurant task (sensors truck, customer, order; action wear_tux) with these Spec: lines. The
  // Spec: text starts on line `spec_line()`.
  std::string write(const std::string& name, const std::vector<std::string>& spec, const std::string& parser = "memory",
                    const std::string& region_file = "restaurant.regions") const {
    std::ofstream out(path(name));
    out << "# test task\n\n======== SETTINGS ========\n\nActions:\nwear_tux, 1\nsmile, 0\n\nCompileOptions:\n"
        << "parser: " << parser << "\n\nCustoms:\nbusy\n\nRegionFile:\n" << region_file
        << "\n\nSensors:\ntruck, 1\ncustomer, 1\norder, 1\n\n======== SPECIFICATION ========\n\nSpec:\n";
    for (const auto& line : spec) out << line << "\n";
    return path(name);
  }
  static int spec_line() { return 26; }  // the line of the first Spec: sentence

 private:
  test_support::TempDir temp_{"mnemo-english"};
};

// The error compiling the task `spec` gives (a test failure when it compiles).
inline Diagnostic error_of(const std::string& spec) {
  try {
    compile_task(spec);
  } catch (const InputError& e) {
    return e.diagnostic();
  }
  ADD_FAILURE() << "compiled without error";
  return {};
}

inline bool has_note(const Diagnostic& d, const std::string& piece) {
  for (const auto& n : d.notes)
    if (n.find(piece) != std::string::npos) return true;
  return false;
}

}  // namespace mnemo::english::testing
