// A shell command run for a test (the built mnemo, usually: MNEMO_BINARY), with its standard output
// and error together as the user's terminal would show them; through the tests' one child runner
// (support/child.hpp), so it too is killed when it has not ended after ten minutes.
#pragma once

#include <string>

#include "support/child.hpp"
#include "support/temp_folder.hpp"

namespace mnemo::test_support {

// The command's output; its exit code in *status when asked (-1 when it had to be killed).
inline std::string shell(const std::string& command, int* status = nullptr) {
  const TempDir dir("mnemo-shell");
  Child child = Child::start({"/bin/sh", "-c", command + " 2>&1"}, dir.path("output"), "/dev/null");
  const int code = child.wait(600);
  if (status) *status = code == 999 ? -1 : code;
  return child.out();
}

}  // namespace mnemo::test_support
