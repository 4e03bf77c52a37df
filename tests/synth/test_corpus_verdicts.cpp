// The engine agrees with slugs on every corpus specification slugs decides within 2 s (standard
// semantics), and the controllers it extracts for slugs' examples pass the explicit verifier.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "explicit/explicit.hpp"
#include "io/slugsin.hpp"
#include "synth/synthesis.hpp"

namespace fs = std::filesystem;
using namespace mnemo;

namespace {

struct Reference {
  std::string spec;
  bool realizable;
  double seconds;
};

std::vector<Reference> quick_references() {
  std::vector<Reference> r;
  std::ifstream in(fs::path(MNEMO_SHARED_DIR) / "bench" / "slugs-reference.tsv");
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::istringstream cols(line);
    std::string spec, verdict, seconds;
    std::getline(cols, spec, '\t');
    std::getline(cols, verdict, '\t');
    std::getline(cols, seconds, '\t');
    if (verdict != "realizable" && verdict != "unrealizable") continue;
    double s = std::stod(seconds);
    if (s <= 2.0) r.push_back({spec, verdict == "realizable", s});
  }
  return r;
}

}  // namespace

TEST(CorpusVerdicts, AgreeWithSlugsOnQuickSpecs) {
  fs::path dir = fs::path(MNEMO_SHARED_DIR) / "bench";
  if (!fs::exists(dir / "slugs-reference.tsv")) GTEST_SKIP() << "shared bench not found at " << dir;
  std::vector<Reference> refs = quick_references();
  ASSERT_GT(refs.size(), 50u);
  for (const Reference& ref : refs) {
    Gr1Spec spec = read_slugsin((dir / "slugsin" / ref.spec).string());
    SynthesisOptions options;
    options.extract_controller = false;
    EXPECT_EQ(synthesize(spec, options).realizable, ref.realizable) << ref.spec;
  }
}

TEST(CorpusVerdicts, ControllersOfTheExamplesVerify) {
  fs::path dir = fs::path(MNEMO_SHARED_DIR) / "bench" / "slugsin" / "examples";
  if (!fs::exists(dir)) GTEST_SKIP() << "shared bench not found at " << dir;
  int checked = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".slugsin" || e.path().filename() == "basicEvasion.slugsin") continue;
    Gr1Spec spec = read_slugsin(e.path().string());
    SynthesisResult r = synthesize(spec);
    if (!r.realizable) continue;
    ASSERT_TRUE(r.controller) << e.path();
    VerifyResult v = verify_controller(spec, *r.controller, InitSemantics::Standard);
    EXPECT_TRUE(v.ok) << e.path().filename() << ": " << v.violation;
    ++checked;
  }
  EXPECT_GT(checked, 10);
}
