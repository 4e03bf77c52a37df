// The docs cannot rot: every command shown in docs/tutorial.md, grammar.md and formats.md is run
// with the built mnemo in a copy of its example folder, and what it prints (standard output, then
// standard error, then the exit code) must be what the document shows (doc_blocks.hpp has the block
// syntax). A control run shows that a wrong output in a document is caught.
#include <gtest/gtest.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <sstream>

#include <sys/wait.h>
#include <unistd.h>

#include "doc_blocks.hpp"
#include "support/child.hpp"
#include "support/temp_folder.hpp"

namespace mnemo::docs {
namespace {

namespace fs = std::filesystem;

struct Ran {
  int exit_code = -1;
  std::string output;  // standard output, then standard error
};

// A reader's session over one document: each example folder copied once, `mnemo` on the PATH.
class Session {
 public:
  explicit Session(const std::string& name) : temp_(std::string("mnemo-docs-").append(name)) {
    fs::create_directories(root_ / "bin");
    fs::create_symlink(fs::absolute(MNEMO_BINARY), root_ / "bin" / "mnemo");
  }

  fs::path folder(const std::string& name) const { return root_ / "work" / name; }

  Ran run(const DocCommand& c) {
    fs::path dir = folder(c.folder);
    if (!copied_.count(c.folder)) {
      fs::create_directories(dir.parent_path());
      fs::copy(fs::path(MNEMO_SOURCE_DIR) / c.folder, dir, fs::copy_options::recursive);
      copied_[c.folder] = true;
    }
    std::ofstream(root_ / "command.sh") << c.command << "\n";
    auto child = test_support::Child::shell("PATH='" + (root_ / "bin").string() + "':\"$PATH\" sh '" + (root_ / "command.sh").string() +
                                                "' < /dev/null",
                                            dir.string(), (root_ / "out").string(), (root_ / "err").string());
    const int code = child.wait(300);
    return {code, slurp(root_ / "out") + slurp(root_ / "err")};
  }

 private:
  test_support::TempDir temp_;
  const fs::path& root_ = temp_.dir();
  std::map<std::string, bool> copied_;
};

// Runs every command of the document, then `after` on the session; returns how many there were.
int check_document(const std::string& relative, const std::function<void(const Session&)>& after = {}) {
  const fs::path path = fs::path(MNEMO_SOURCE_DIR) / relative;
  EXPECT_TRUE(fs::exists(path)) << path;
  std::vector<DocCommand> commands = doc_commands(slurp(path));
  Session session(fs::path(relative).stem().string());
  for (const DocCommand& c : commands) {
    SCOPED_TRACE(relative + ":" + std::to_string(c.line) + ": $ " + c.command);
    EXPECT_TRUE(fs::is_directory(fs::path(MNEMO_SOURCE_DIR) / c.folder)) << "no folder " << c.folder;
    if (!fs::is_directory(fs::path(MNEMO_SOURCE_DIR) / c.folder)) continue;
    Ran r = session.run(c);
    EXPECT_EQ(r.exit_code, c.exit_code);
    EXPECT_EQ(without_wall_times(r.output), without_wall_times(c.expected));
  }
  if (after) after(session);
  return static_cast<int>(commands.size());
}

// The tutorial's pictures are the map.svg files its simulate commands write (the restaurant's two:
// raw LTL forgetting the truck, the memory grammar remembering it).
TEST(Docs, EveryCommandOfTheTutorialPrintsWhatItShows) {
  EXPECT_GE(check_document("docs/tutorial.md",
                           [](const Session& s) {
                             const fs::path docs = fs::path(MNEMO_SOURCE_DIR) / "docs";
                             EXPECT_EQ(slurp(s.folder("examples/tutorial") / "out" / "map.svg"), slurp(docs / "tutorial-map.svg"));
                             EXPECT_EQ(slurp(s.folder("examples/restaurant") / "ltl" / "map.svg"), slurp(docs / "restaurant-ltl-map.svg"));
                             EXPECT_EQ(slurp(s.folder("examples/restaurant") / "memory" / "map.svg"),
                                       slurp(docs / "restaurant-memory-map.svg"));
                           }),
            7);
}

TEST(Docs, EveryCommandOfTheFormatsPrintsWhatItShows) { EXPECT_GE(check_document("docs/formats.md"), 8); }
TEST(Docs, EveryCommandOfTheGrammarPrintsWhatItShows) { EXPECT_GE(check_document("docs/grammar.md"), 4); }

// The grammar reference is tested against the parser's own table of forms (kForms, whose hints the
// parser prints after a syntax error): each hint is in grammar.md, word for word.
TEST(Docs, TheGrammarListsEveryFormOfTheParser) {
  std::string parser = slurp(fs::path(MNEMO_SOURCE_DIR) / "src" / "english" / "sentence_forms.cpp");
  std::string grammar = slurp(fs::path(MNEMO_SOURCE_DIR) / "docs" / "grammar.md");
  for (std::size_t at; (at = grammar.find("\\|")) != std::string::npos;) grammar.replace(at, 2, "|");
  const std::size_t from = parser.find("kForms[] = {");
  ASSERT_NE(from, std::string::npos);
  const std::string table = parser.substr(from, parser.find("};", from) - from);
  static const std::regex hint("\\{\"[a-z]+\", \"([^\"]+)\", (true|false)\\}");
  int forms = 0;
  for (std::sregex_iterator it(table.begin(), table.end(), hint), end; it != end; ++it, ++forms)
    EXPECT_NE(grammar.find("`" + (*it)[1].str() + "`"), std::string::npos) << (*it)[1] << " is not in docs/grammar.md";
  EXPECT_GE(forms, 20);
}

// Issue #21: every one of the 22 patterns of Menghi et al.'s catalogue is named (in bold, as each
// section introduces it) in grammar.md's "Mission patterns".
TEST(Docs, TheGrammarNamesEveryPatternOfTheCatalogue) {
  std::string grammar = slurp(fs::path(MNEMO_SOURCE_DIR) / "docs" / "grammar.md");
  const std::size_t from = grammar.find("\n## Mission patterns");
  ASSERT_NE(from, std::string::npos);
  std::string section = grammar.substr(from, grammar.find("\n## ", from + 1) - from);
  for (char& c : section) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const std::vector<std::string> catalogue = {
      "visit", "sequenced visit", "ordered visit", "strict ordered visit", "fair visit", "patrolling",
      "sequenced patrolling", "ordered patrolling", "strict ordered patrolling", "fair patrolling",
      "past avoidance", "global avoidance", "future avoidance", "upper restricted avoidance",
      "lower restricted avoidance", "exact restricted avoidance", "instantaneous reaction", "delayed reaction",
      "prompt reaction", "bound reaction", "bound delay", "wait"};
  ASSERT_EQ(catalogue.size(), 22u);
  for (const auto& name : catalogue)
    EXPECT_NE(section.find("**" + name + "**"), std::string::npos) << name << " is not named in the Mission patterns";
  EXPECT_EQ(section.find("not a sentence of mnemo"), std::string::npos);
}

TEST(DocBlocks, CommandsOutputsAndExitCodesAreReadFromConsoleBlocks) {
  auto c = doc_commands("text\n```console examples/x\n$ mnemo a\nline 1\n\n(exit 2)\n$ ls\nf\n```\n"
                        "```sh\n$ not a command\n```\n```console examples/y\nno command yet\n$ b\n```\n");
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].folder, "examples/x");
  EXPECT_EQ(c[0].line, 3);
  EXPECT_EQ(c[0].command, "mnemo a");
  EXPECT_EQ(c[0].expected, "line 1\n\n");
  EXPECT_EQ(c[0].exit_code, 2);
  EXPECT_EQ(c[1].expected, "f\n");
  EXPECT_EQ(c[1].exit_code, 0);
  EXPECT_EQ(c[2].folder, "examples/y");
  EXPECT_EQ(c[2].expected, "");
}

TEST(DocBlocks, OnlyWallTimesAreNormalised) {
  EXPECT_EQ(without_wall_times("simulated 30.0 s in 0.001 s (601 ticks"), "simulated 30.0 s in ... s (601 ticks");
  EXPECT_NE(without_wall_times("goal 0 reached 14 times"), without_wall_times("goal 0 reached 15 times"));
}

// The control: a command whose shown output or exit code is wrong fails the comparison.
TEST(DocBlocks, AWrongOutputIsCaught) {
  Session session("control");
  DocCommand c{"examples/tutorial", 1, "mnemo synth house.spec", "RESULT: realizable\n", 0};
  Ran right = session.run(c);
  EXPECT_EQ(right.output, c.expected);
  EXPECT_EQ(right.exit_code, 0);
  c.command = "mnemo synth nowhere.spec";
  Ran wrong = session.run(c);
  EXPECT_NE(wrong.output, c.expected);
  EXPECT_EQ(wrong.exit_code, 2);
}

}  // namespace
}  // namespace mnemo::docs
