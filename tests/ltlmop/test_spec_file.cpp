// LTLMoP's task files (ltlmop/spec_file.hpp): every header is read, the Spec: text keeps each line
// with its number (so diagnostics point at the true place), CRLF files read the same, malformed
// lines are located, and every .spec of the corpus reads.
#include <algorithm>

#include <gtest/gtest.h>

#include "corpus.hpp"
#include "io/text_file.hpp"
#include "ltlmop/lines.hpp"
#include "ltlmop/spec_file.hpp"

namespace mnemo::ltlmop {
namespace {

using test::corpus_dir;
using test::corpus_files;

const char* kSmall =
    "# a comment\n"
    "\n"
    "=== SETTINGS ===\n"
    "\n"
    "Actions: # state 1 = enabled\n"
    "pick_up, 1\n"
    "drop,0\n"
    "\n"
    "CompileOptions:\n"
    "convexify: True\n"
    "parser: structured\n"
    "\n"
    "CurrentConfigName:\n"
    "Basic Simulation\n"
    "\n"
    "Customs: # custom propositions\n"
    "carrying\n"
    "\n"
    "RegionFile: # relative path\n"
    "maps/floor.regions\n"
    "\n"
    "Sensors:\n"
    "fire, 0\n"
    "person, 1\n"
    "\n"
    "==================== SPECIFICATION ====\n"
    "\n"
    "RegionMapping: # decomposition\n"
    "living = p4\n"
    "others = \n"
    "between$r1$and$r2$ = p1, p2\n"
    "\n"
    "Spec: # structured English\n"
    "# Initial conditions\n"
    "Robot starts in porch\n"
    "\n"
    "visit living\n";

TEST(SpecFile, ReadsEveryHeader) {
  SpecFile s = parse_spec_file(kSmall, "dir/task.spec");
  ASSERT_EQ(s.actions.size(), 2u);
  EXPECT_EQ(s.actions[0].name, "pick_up");
  EXPECT_TRUE(s.actions[0].enabled);
  EXPECT_EQ(s.actions[1].name, "drop");
  EXPECT_FALSE(s.actions[1].enabled);
  EXPECT_EQ(s.actions[1].where.line, 7);
  EXPECT_EQ(s.actions[1].where.column, 1);
  EXPECT_EQ(s.enabled_actions(), std::vector<std::string>{"pick_up"});
  EXPECT_EQ(s.enabled_sensors(), std::vector<std::string>{"person"});
  ASSERT_EQ(s.customs.size(), 1u);
  EXPECT_EQ(s.customs[0].name, "carrying");
  EXPECT_EQ(s.compile_options.at("convexify"), "True");
  EXPECT_EQ(s.compile_options.at("parser"), "structured");
  EXPECT_EQ(s.region_file, "maps/floor.regions");
  EXPECT_EQ(s.region_file_where.line, 20);
  EXPECT_EQ(s.region_path(), "dir/maps/floor.regions");
  ASSERT_EQ(s.region_mapping.size(), 3u);
  EXPECT_EQ(s.region_mapping[0], (std::pair<std::string, std::string>{"living", "p4"}));
  EXPECT_EQ(s.region_mapping[1], (std::pair<std::string, std::string>{"others", ""}));
  EXPECT_EQ(s.region_mapping[2].first, "between$r1$and$r2$");
}

TEST(SpecFile, SpecKeepsEveryLineWithItsNumber) {
  SpecFile s = parse_spec_file(kSmall, "task.spec");
  ASSERT_EQ(s.spec.size(), 4u);
  EXPECT_EQ(s.spec[0].line, 34);
  EXPECT_EQ(s.spec[0].text, "# Initial conditions");
  EXPECT_EQ(s.spec[1].line, 35);
  EXPECT_EQ(s.spec[1].text, "Robot starts in porch");
  EXPECT_EQ(s.spec[2].line, 36);
  EXPECT_EQ(s.spec[2].text, "");
  EXPECT_EQ(s.spec[3].line, 37);
}

TEST(SpecFile, SpecEndsAtAKnownHeaderOnly) {
  SpecFile s = parse_spec_file("Spec:\nvisit a\nNote:\nvisit b\nSensors:\nx, 1\n", "t.spec");
  ASSERT_EQ(s.spec.size(), 3u);  // "Note:" is not one of LTLMoP's headers: it stays a line of text
  EXPECT_EQ(s.spec[1].text, "Note:");
  ASSERT_EQ(s.sensors.size(), 1u);
}

TEST(SpecFile, WindowsLineEndings) {
  SpecFile s = parse_spec_file("Sensors:\r\nfire, 1\r\n\r\nSpec:\r\nvisit a\r\n", "t.spec");
  ASSERT_EQ(s.sensors.size(), 1u);
  EXPECT_TRUE(s.sensors[0].enabled);
  ASSERT_EQ(s.spec.size(), 1u);
  EXPECT_EQ(s.spec[0].text, "visit a");
}

SourceLocation error_of(const std::string& text) {
  try {
    parse_spec_file(text, "bad.spec");
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostic().where.file, "bad.spec");
    return e.diagnostic().where;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return {};
}

TEST(SpecFile, MalformedLinesAreLocated) {
  auto w = error_of("Sensors:\nfire, 2\n");
  EXPECT_EQ(w.line, 2);
  EXPECT_EQ(w.column, 7);
  w = error_of("\nActions:\npick_up\n");
  EXPECT_EQ(w.line, 3);
  EXPECT_EQ(w.column, 1);
  w = error_of("Actions:\n  , 1\n");
  EXPECT_EQ(w.line, 2);
  w = error_of("Customs:\nfine\n2bad\n");
  EXPECT_EQ(w.line, 3);
  EXPECT_EQ(w.column, 1);
  w = error_of("Sensors:\nfire, 1\n\nActions:\nfire, 1\n");  // one name, two propositions
  EXPECT_EQ(w.line, 5);
  w = error_of("RegionMapping:\nliving p4\n");
  EXPECT_EQ(w.line, 2);
  w = error_of("CompileOptions:\nconvexify True\n");
  EXPECT_EQ(w.line, 2);
  w = error_of("RegionFile:\na.regions\nb.regions\n");
  EXPECT_EQ(w.line, 3);
}

TEST(SpecFile, EveryCorpusFileReads) {
  auto files = corpus_files(".spec");
  if (files.empty()) GTEST_SKIP() << "no LTLMoP corpus at " << corpus_dir();
  for (const auto& f : files) {
    SCOPED_TRACE(f);
    SpecFile s = read_spec_file(f);
    EXPECT_FALSE(s.region_file.empty());
    EXPECT_FALSE(s.spec.empty());
    EXPECT_FALSE(s.actions.empty());
    // Line numbers are true: each kept line is the file's line with that number.
    auto lines = split_lines(read_text_file(f));
    for (const auto& l : s.spec) {
      ASSERT_GE(l.line, 1);
      ASSERT_LE(l.line, static_cast<int>(lines.size()));
      EXPECT_EQ(lines[l.line - 1].text, l.text);
    }
    // The text runs to the end of the file (Spec: is the last header LTLMoP writes).
    EXPECT_EQ(s.spec.back().line, static_cast<int>(lines.size()));
  }
}

TEST(SpecFile, FirefightingSettings) {
  auto path = corpus_dir() / "firefighting" / "firefighting.spec";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << path;
  SpecFile s = read_spec_file(path.string());
  EXPECT_EQ(s.enabled_sensors(), (std::vector<std::string>{"person", "hazardous_item"}));
  EXPECT_EQ(s.enabled_actions(), (std::vector<std::string>{"pick_up", "drop", "radio"}));
  ASSERT_EQ(s.customs.size(), 1u);
  EXPECT_EQ(s.customs[0].name, "carrying_item");
  EXPECT_EQ(s.compile_options.at("use_region_bit_encoding"), "True");
  EXPECT_EQ(s.compile_options.at("synthesizer"), "jtlv");
  EXPECT_TRUE(std::filesystem::exists(s.region_path()));
  auto sentence = std::find_if(s.spec.begin(), s.spec.end(),
                               [](const SpecLine& l) { return l.text == "Robot starts in porch with false"; });
  ASSERT_NE(sentence, s.spec.end());
  EXPECT_EQ(sentence->line, 51);
}

// People write `RegionFile: map.regions` by hand; LTLMoP writes the value on the next line. Both read
// the same, and errors still point into the header's line.
TEST(SpecFile, HeaderWithItsValueOnTheSameLine) {
  SpecFile s = parse_spec_file(
      "RegionFile: maps/floor.regions\nSensors: person, 1\nfire, 0\n\nCustoms: carrying\n\nSpec:\nvisit living\n",
      "dir/task.spec");
  EXPECT_EQ(s.region_file, "maps/floor.regions");
  EXPECT_EQ(s.region_file_where.line, 1);
  EXPECT_EQ(s.region_file_where.column, 13);
  ASSERT_EQ(s.sensors.size(), 2u);
  EXPECT_EQ(s.sensors[0].name, "person");
  EXPECT_EQ(s.sensors[0].where.column, 10);
  EXPECT_EQ(s.sensors[1].name, "fire");
  ASSERT_EQ(s.customs.size(), 1u);
  EXPECT_EQ(s.customs[0].name, "carrying");
  ASSERT_EQ(s.spec.size(), 1u);
  try {
    parse_spec_file("Sensors: person\n", "t.spec");
    FAIL() << "a sensor without its state was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostic().where.line, 1);
    EXPECT_EQ(e.diagnostic().where.column, 10);
    EXPECT_EQ(e.diagnostic().where.text, "Sensors: person");
  }
}

TEST(SpecFile, MissingFileIsAnInputError) { EXPECT_THROW(read_spec_file("/nonexistent/x.spec"), InputError); }

}  // namespace
}  // namespace mnemo::ltlmop
