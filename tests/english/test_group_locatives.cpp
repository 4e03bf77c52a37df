// Locatives as group members (issue #20: `group SeekingSpots is Office, Gym, between Tree and Wall`):
// a group of names and locative phrases means, under `any`/`all`, exactly what the members written
// out give; the memory a `visit all` creates is described in the user's words; a bad member phrase
// is located at the phrase.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "english/compile.hpp"
#include "task_files.hpp"

namespace mnemo::english {
namespace {

using testing::error_of;

// A task on examples/locatives' map (regions north, south, A, B, pond; sensor visitor, action beep).
class LocativeTask {
 public:
  LocativeTask() {
    std::filesystem::copy_file(std::string(MNEMO_SOURCE_DIR) + "/examples/locatives/locatives.regions", dir_ / "map.regions");
  }
  std::string write(const std::string& name, const std::vector<std::string>& spec, const std::string& parser) const {
    std::string path = (dir_ / name).string();
    std::ofstream out(path);
    out << "======== SETTINGS ========\n\nActions:\nbeep, 1\n\nCompileOptions:\nparser: " << parser
        << "\n\nRegionFile:\nmap.regions\n\nSensors:\nvisitor, 1\n\n======== SPECIFICATION ========\n\nSpec:\n";
    for (const auto& line : spec) out << line << "\n";
    return path;
  }
  static constexpr int kSpecLine = 18;

 private:
  test_support::TempDir temp_{"mnemo-group-locatives"};
  const std::filesystem::path& dir_ = temp_.dir();
};

Formula user_part(const Gr1Spec& spec, Part part) {
  std::vector<Formula> fs;
  for (const auto& r : spec[part])
    if (r.origin >= 0) fs.push_back(r.formula);
  return f_and(fs);
}

// Equal on every assignment of the variables (both specs have the same variables, in order).
bool same_meaning(const Formula& a, const Formula& b, std::size_t vars) {
  for (std::uint32_t bits = 0; bits < (1u << (2 * vars)); ++bits) {
    std::vector<bool> now(vars), next(vars);
    for (std::size_t i = 0; i < vars; ++i) now[i] = (bits >> i) & 1u, next[i] = (bits >> (vars + i)) & 1u;
    if (evaluate(a, now, next) != evaluate(b, now, next)) return false;
  }
  return true;
}

TEST(GroupLocatives, AGroupMeansItsMembersWrittenOut) {
  LocativeTask dir;
  const std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>> pairs = {
      {{"group Spots is north, between A and B", "visit all Spots"}, {"visit north", "visit between A and B"}},
      {{"group Spots is north and the region between A and B", "if you are in any Spots then do beep"},
       {"if you are in north or between A and B then do beep"}},
      {{"group Spots are near pond, within 10 of north", "always not any Spots"},
       {"always not near pond", "always not within 10 of north"}},
      {{"group Spots is south, between A and B", "if you are sensing visitor then visit all Spots"},
       {"if you are sensing visitor then visit south", "if you are sensing visitor then visit between A and B"}},
  };
  for (const auto& [grouped, written] : pairs) {
    CompiledTask a = compile_task(dir.write("group.spec", grouped, "structured"));
    CompiledTask b = compile_task(dir.write("written.spec", written, "structured"));
    ASSERT_EQ(a.spec.names(), b.spec.names()) << grouped[0];
    ASSERT_EQ(a.regions, b.regions) << grouped[0];  // the same pieces: the locative was cut as a group member
    EXPECT_GT(a.decomposition.piece_count(), 5) << grouped[0];
    for (Part p : kAllParts)
      EXPECT_TRUE(same_meaning(user_part(a.spec, p), user_part(b.spec, p), a.spec.variables.size()))
          << grouped[0] << ": " << section_name(p);
  }
}

TEST(GroupLocatives, TheMemoryGrammarNamesTheMembersInTheUsersWords) {
  LocativeTask dir;
  CompiledTask t = compile_task(dir.write("memory.spec",
      {"group Spots is north, between A and B", "visit all Spots"},  // type 2: one memory a member
      "memory"));
  ASSERT_EQ(t.memories.size(), 2u);
  bool described = false;
  for (const auto& m : t.memories) described = described || m.remembers.find("between A and B") != std::string::npos;
  EXPECT_TRUE(described);
  for (const auto& m : t.memories) EXPECT_EQ(m.name.find('$'), std::string::npos) << m.name;
}

TEST(GroupLocatives, ABadMemberIsLocatedAtItsPhrase) {
  LocativeTask dir;
  Diagnostic d = error_of(dir.write("bad.spec", {"group Spots is north, between A and Q", "visit all Spots"}, "structured"));
  EXPECT_EQ(d.where.line, LocativeTask::kSpecLine);
  EXPECT_EQ(d.where.column, 23);  // "between A and Q"
  EXPECT_NE(d.message.find("unknown region 'Q'"), std::string::npos) << d.message;

  d = error_of(dir.write("bad.spec", {"group Spots is north, between A", "visit all Spots"}, "structured"));
  EXPECT_EQ(d.where.line, LocativeTask::kSpecLine);
  EXPECT_NE(d.message.find("expected 'and <region>'"), std::string::npos) << d.message;

  d = error_of(dir.write("bad.spec", {"group Spots is north, within 10 of", "visit all Spots"}, "structured"));
  EXPECT_NE(d.message.find("expected a region of the map after 'within 10 of'"), std::string::npos) << d.message;
}

}  // namespace
}  // namespace mnemo::english
