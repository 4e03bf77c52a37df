// The files a command writes: all of them or none, so bad input or a failure never leaves a
// half-written or partial set of outputs behind (each file atomic via io/text_file.hpp).
#pragma once

#include <string>
#include <vector>

namespace mnemo::cli {

struct Output {
  std::string path;  // "-" is stdout (not written by write_all)
  std::string content;
};

// Before long work, and so that a bad path costs nothing: the file's folder exists and may be
// written. Throws InputError naming the file.
void check_writable(const std::string& path);

// All outputs or none: a failure after some were written removes the ones this run created.
void write_all(const std::vector<Output>& outputs);

}  // namespace mnemo::cli
