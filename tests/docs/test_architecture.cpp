// docs/architecture.md, the newcomer's map, stays true: every path it names exists, every folder of
// src/ sits on one of its layers, and no `#include` of src/ climbs to a higher layer or sideways to
// a folder on the same layer (as the page says). A control shows the include check can fail.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "doc_blocks.hpp"

namespace mnemo::docs {
namespace {

namespace fs = std::filesystem;
const fs::path kRoot = MNEMO_SOURCE_DIR;

std::string architecture() { return slurp((kRoot / "docs" / "architecture.md").string()); }

// folder -> layer, from the lines `layer N  a b c   what they are`.
std::map<std::string, int> layers(const std::string& page) {
  std::map<std::string, int> out;
  static const std::regex line(R"(^layer +(\d+) +([a-z0-9_]+(?: [a-z0-9_]+)*) {2,})");
  std::istringstream in(page);
  std::string l;
  while (std::getline(in, l)) {
    std::smatch m;
    if (!std::regex_search(l, m, line)) continue;
    std::istringstream names(m[2].str());
    for (std::string n; names >> n;) out[n] = std::stoi(m[1]);
  }
  return out;
}

struct Climb {
  std::string file, included;
};

// The includes of src/ that go to a folder not strictly below the including one.
std::vector<Climb> climbs(const std::map<std::string, int>& layer) {
  std::vector<Climb> out;
  static const std::regex include(R"re(#include "([a-z0-9_]+)/)re");
  for (const auto& e : fs::recursive_directory_iterator(kRoot / "src")) {
    const std::string ext = e.path().extension().string();
    if (!e.is_regular_file() || (ext != ".cpp" && ext != ".hpp")) continue;
    const std::string folder = fs::relative(e.path(), kRoot / "src").begin()->string();
    const std::string text = slurp(e.path().string());
    for (std::sregex_iterator m(text.begin(), text.end(), include), end; m != end; ++m) {
      const std::string to = (*m)[1];
      if (to == folder || !layer.count(to) || !layer.count(folder)) continue;
      if (layer.at(to) >= layer.at(folder)) out.push_back({fs::relative(e.path(), kRoot).string(), to});
    }
  }
  return out;
}

TEST(Architecture, EveryPathThePageNamesExists) {
  const std::string page = architecture();
  ASSERT_FALSE(page.empty()) << "no docs/architecture.md";
  // `src/x/`, `tests/x/`, `docs/x.md`, `web/`, `bench/`, and a header or source named by its folder
  // (`robot/make_robot.cpp`, `exec/handlers.hpp`: under src/).
  static const std::regex path(R"(`((?:src|tests|docs|web|bench|examples|scripts)(?:/[A-Za-z0-9_.-]+)*/?)`)");
  static const std::regex source(R"(`([a-z0-9_]+(?:/[a-z0-9_]+)*/[a-z_0-9]+\.(?:hpp|cpp))`)");
  int named = 0;
  for (std::sregex_iterator m(page.begin(), page.end(), path), end; m != end; ++m, ++named)
    EXPECT_TRUE(fs::exists(kRoot / (*m)[1].str())) << "docs/architecture.md names " << (*m)[1] << ", which is not there";
  for (std::sregex_iterator m(page.begin(), page.end(), source), end; m != end; ++m, ++named) {
    const std::string p = (*m)[1];
    EXPECT_TRUE(fs::exists(kRoot / "src" / p) || fs::exists(kRoot / p)) << "docs/architecture.md names " << p;
  }
  EXPECT_GT(named, 30);
}

TEST(Architecture, EveryFolderOfSrcIsOnOneLayer) {
  const auto layer = layers(architecture());
  std::set<std::string> folders;
  for (const auto& e : fs::directory_iterator(kRoot / "src"))
    if (e.is_directory()) folders.insert(e.path().filename().string());
  for (const auto& f : folders) EXPECT_TRUE(layer.count(f)) << "src/" << f << " is on no layer of docs/architecture.md";
  for (const auto& [f, n] : layer) EXPECT_TRUE(folders.count(f)) << "layer " << n << " names " << f << ", not a folder of src/";
}

TEST(Architecture, NoIncludeClimbsALayer) {
  for (const auto& c : climbs(layers(architecture())))
    ADD_FAILURE() << c.file << " includes " << c.included << "/, which is not below it in docs/architecture.md";
}

// Control: with exec/ put on the top layer, the folders that include it (sim, analysis, robot, the
// faces) include upward, and the check says so.
TEST(Architecture, ControlAMisplacedFolderIsCaught) {
  auto layer = layers(architecture());
  ASSERT_TRUE(layer.count("exec"));
  EXPECT_TRUE(climbs(layer).empty());
  layer["exec"] = 100;
  EXPECT_FALSE(climbs(layer).empty());
}

}  // namespace
}  // namespace mnemo::docs
