#include "doc_blocks.hpp"

#include "support/child.hpp"

#include <fstream>
#include <regex>
#include <sstream>

namespace mnemo::docs {

std::string slurp(const std::string& path) { return test_support::Child::slurp(path); }

std::vector<DocCommand> doc_commands(const std::string& markdown) {
  std::vector<DocCommand> out;
  std::istringstream in(markdown);
  std::string line, folder;
  bool inside = false, has_command = false;
  int number = 0;
  const std::string open = "```console ";
  while (std::getline(in, line)) {
    ++number;
    if (!inside) {
      if (line.rfind(open, 0) == 0) {
        inside = true;
        has_command = false;
        folder = line.substr(open.size());
      }
      continue;
    }
    if (line == "```") {
      inside = false;
      continue;
    }
    if (line.rfind("$ ", 0) == 0) {
      out.push_back({folder, number, line.substr(2), "", 0});
      has_command = true;
      continue;
    }
    if (has_command) out.back().expected += line + "\n";
  }
  static const std::regex exit_line("\\(exit ([0-9]+)\\)\n$");
  for (DocCommand& c : out) {
    std::smatch m;
    if (std::regex_search(c.expected, m, exit_line)) {
      c.exit_code = std::stoi(m[1]);
      c.expected.erase(static_cast<std::size_t>(m.position(0)));
    }
  }
  return out;
}

std::string without_wall_times(const std::string& text) {
  static const std::regex wall(" in [0-9]+\\.[0-9]+ s \\(");
  return std::regex_replace(text, wall, " in ... s (");
}

}  // namespace mnemo::docs
