// One table of exit codes: README.md's "Exit codes" and `mnemo --help` say the same, word for word
// (the README's `code` marks aside), and every code of diag/diagnostic.hpp's ExitCode has its row.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "doc_blocks.hpp"
#include "support/shell.hpp"

namespace mnemo::docs {
namespace {

std::string help_text() { return test_support::shell(std::string("'") + MNEMO_BINARY + "' --help"); }

// code -> meaning, from the rows `| N | meaning |` after the README's "### Exit codes".
std::map<int, std::string> readme_table() {
  std::map<int, std::string> out;
  std::istringstream in(slurp(std::string(MNEMO_SOURCE_DIR) + "/README.md"));
  std::string line;
  bool section = false;
  static const std::regex row("^\\| ([0-9]+) \\| (.*) \\|$");
  while (std::getline(in, line)) {
    if (line.rfind("#", 0) == 0) section = line == "### Exit codes";
    std::smatch m;
    if (section && std::regex_match(line, m, row)) {
      std::string text = m[2];
      text.erase(std::remove(text.begin(), text.end(), '`'), text.end());
      out[std::stoi(m[1])] = text;
    }
  }
  return out;
}

// code -> meaning, from "Exit codes:" of --help: `  N  text`, continued on lines indented further.
std::map<int, std::string> help_table(const std::string& help) {
  std::map<int, std::string> out;
  std::istringstream in(help);
  std::string line;
  bool section = false;
  int code = -1;
  static const std::regex entry("^  ([0-9]+)  (.*)$"), more("^     +(.*)$");
  while (std::getline(in, line)) {
    if (line == "Exit codes:") {
      section = true;
      continue;
    }
    if (!section) continue;
    std::smatch m;
    if (std::regex_match(line, m, entry)) {
      code = std::stoi(m[1]);
      out[code] = m[2];
    } else if (code >= 0 && std::regex_match(line, m, more)) {
      out[code].append(1, ' ').append(m[1].str());
    } else {
      break;
    }
  }
  return out;
}

TEST(ExitCodes, TheReadmeTableAndHelpSayTheSame) {
  auto readme = readme_table();
  auto help = help_table(help_text());
  ASSERT_EQ(readme.size(), 5u);
  EXPECT_EQ(help, readme);
}

TEST(ExitCodes, EveryExitCodeOfTheProgramHasItsRow) {
  std::string header = slurp(std::string(MNEMO_SOURCE_DIR) + "/src/diag/diagnostic.hpp");
  std::size_t from = header.find("enum class ExitCode");
  ASSERT_NE(from, std::string::npos);
  std::string body = header.substr(from, header.find("};", from) - from);
  static const std::regex value("= ([0-9]+),");
  auto readme = readme_table();
  int codes = 0;
  for (std::sregex_iterator it(body.begin(), body.end(), value), end; it != end; ++it, ++codes)
    EXPECT_TRUE(readme.count(std::stoi((*it)[1]))) << "exit " << (*it)[1] << " is not in README.md's table";
  EXPECT_GE(codes, 5);
}

// The control: a help text that leaves a code out (as --help once left out 4) differs.
TEST(ExitCodes, AHelpMissingACodeDiffers) {
  auto help = help_table("Exit codes:\n  0  success\n  1  unrealizable\n     or a violation\nUsage: mnemo\n");
  EXPECT_EQ(help, (std::map<int, std::string>{{0, "success"}, {1, "unrealizable or a violation"}}));
  EXPECT_NE(help, readme_table());
}

}  // namespace
}  // namespace mnemo::docs
