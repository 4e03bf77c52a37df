// A shell command run for a test (the built mnemo, usually: MNEMO_BINARY), with its standard output
// and error together as the user's terminal would show them.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace mnemo::test_support {

// The command's output; its exit code in *status when asked (-1 when it did not exit normally).
inline std::string shell(const std::string& command, int* status = nullptr) {
  std::string out;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) {
    if (status) *status = -1;
    return out;
  }
  char chunk[4096];
  while (std::size_t n = std::fread(chunk, 1, sizeof chunk, pipe)) out.append(chunk, n);
  const int s = ::pclose(pipe);
  if (status) *status = WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  return out;
}

}  // namespace mnemo::test_support
