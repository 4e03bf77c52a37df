// The commands shown in the docs, read out of their Markdown so that a test can run them.
//
// A block fenced as ```console FOLDER holds `$ COMMAND` lines, each followed by what the command
// prints: its standard output, then its standard error, then, when the exit code is not 0, a last
// line `(exit N)`. FOLDER (relative to the source tree, e.g. examples/tutorial) is copied once per
// document into a temporary folder where the document's commands run in order, so a command sees
// the files the ones before it wrote, as in a reader's session.
#pragma once

#include <string>
#include <vector>

namespace mnemo::docs {

struct DocCommand {
  std::string folder;   // the block's FOLDER
  int line = 0;         // of the `$` line in the document
  std::string command;  // after "$ "
  std::string expected; // the lines after it, each ending in '\n' (the exit line taken off)
  int exit_code = 0;
};

std::vector<DocCommand> doc_commands(const std::string& markdown);

// The whole of a file ("" when it cannot be read).
std::string slurp(const std::string& path);

// The one normalisation: wall-clock times ("in 0.001 s (" of simulate's summary) compare as equal.
std::string without_wall_times(const std::string& text);

}  // namespace mnemo::docs
