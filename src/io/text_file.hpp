// Whole-file reading and all-or-nothing writing, shared by every reader and writer.
#pragma once

#include <string>

namespace mnemo {

// The file's bytes; throws InputError naming the file when it cannot be read.
std::string read_text_file(const std::string& path);

// Writes `content` to `path` atomically: to a temporary file beside it, then renamed over it, so a
// failure never leaves a half-written output. Throws InputError when the file cannot be written.
void write_text_file(const std::string& path, const std::string& content);

// `s` without leading and trailing white space: every line-based reader needs it.
std::string trim(const std::string& s);

}  // namespace mnemo
