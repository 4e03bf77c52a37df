// Issue #21, "meaning, by an explicit oracle": for each mission pattern and random small instances,
// random lassos over the places, a sensor and an action; a lasso satisfies the catalogue's LTL
// template (lasso_oracle.hpp, code independent of the compiler) exactly when it can be extended
// with memory values to a run of the compiled formulas. Both directions, counterexamples printed.
//
// The compiled formulas are taken WITHOUT the stay-there conditions: a stay deliberately restricts
// runs (the robot does not move in the step a sensor sets a memory), so with it some runs of the
// template have no compiled counterpart by design; the meaning is the formulas' without them.
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>

#include <map>
#include <random>
#include <set>

#include "helpers.hpp"
#include "lasso_oracle.hpp"
#include "mission_patterns.hpp"

namespace mnemo::english {
namespace {

using namespace oracle;
using testing::MissionPattern;
using testing::PatternInstance;

// Lassos a pattern: a few thousand in Release (about a second a pattern on the loaded machine);
// under ASan+UBSan, some 30 times slower, a tenth of them keeps the test in seconds.
#ifdef __SANITIZE_ADDRESS__
constexpr int kLassos = 300;
#else
constexpr int kLassos = 3000;
#endif

const std::vector<std::string> kPlaces = {"kitchen", "lab", "ward", "office", "hall"};

Vocabulary mission_vocabulary() {
  Vocabulary v;
  v.add("s", PropKind::Sensor);
  v.add("t", PropKind::Sensor);
  v.add("a", PropKind::Action);
  v.add("b", PropKind::Action);
  for (const auto& p : kPlaces) v.add(p, PropKind::Region);
  v.add("stay_there", PropKind::Stay);
  return v;
}

// Small lassos, drawn four ways so that both verdicts are common: uniformly; mostly among the
// instance's places; walking the instance's places in their order with waits and detours; and as
// a loop of whole rounds of the places in order (what a patrol does), with a detour now and then.
Lasso random_lasso(std::mt19937& rng, const Vocabulary& v, const PatternInstance& inst) {
  auto coin = [&](double p) { return std::uniform_real_distribution<double>(0, 1)(rng) < p; };
  auto pick = [&](std::size_t n) { return static_cast<std::size_t>(std::uniform_int_distribution<std::size_t>(0, n - 1)(rng)); };
  const int mode = static_cast<int>(pick(inst.places.empty() ? 1 : 4));
  std::vector<int> all;
  for (const auto& p : kPlaces) all.push_back(v.find(p));
  all.push_back(-1);
  std::size_t cursor = 0;
  double sensed = coin(0.5) ? 0.1 : 0.35;
  auto step = [&](int place) {
    Step s;
    s.place = place;
    s.props.assign(v.propositions().size(), false);
    s.props[static_cast<std::size_t>(v.find("s"))] = coin(sensed);
    s.props[static_cast<std::size_t>(v.find("t"))] = coin(0.3);
    s.props[static_cast<std::size_t>(v.find("a"))] = coin(0.5);
    s.props[static_cast<std::size_t>(v.find("b"))] = coin(0.3);
    return s;
  };
  auto place = [&]() {
    if (mode == 0 || coin(0.15)) return all[pick(all.size())];
    if (mode == 1) return inst.places[pick(inst.places.size())];
    int p = inst.places[cursor % inst.places.size()];
    if (coin(0.6)) ++cursor;
    return p;
  };
  Lasso l;
  const std::size_t prefix = pick(7);
  for (std::size_t k = 0; k < prefix; ++k) l.prefix.push_back(step(place()));
  if (mode == 3) {
    const std::size_t rounds = 1 + pick(2);
    for (std::size_t r = 0; r < rounds; ++r)
      for (int p : inst.places) {
        if (coin(0.2)) l.loop.push_back(step(all[pick(all.size())]));
        l.loop.push_back(step(p));
        if (coin(0.2)) l.loop.push_back(step(p));
      }
    return l;
  }
  const std::size_t loop = 1 + pick(6);
  for (std::size_t k = 0; k < loop; ++k) l.loop.push_back(step(place()));
  return l;
}

PatternInstance random_instance(std::mt19937& rng, const MissionPattern& p, const Vocabulary& v) {
  PatternInstance inst;
  std::vector<std::string> pool = kPlaces;
  std::shuffle(pool.begin(), pool.end(), rng);
  int count = std::uniform_int_distribution<int>(p.min_places, p.max_places)(rng);
  for (int k = 0; k < count; ++k) {
    inst.names.push_back(pool[static_cast<std::size_t>(k)]);
    inst.places.push_back(v.find(pool[static_cast<std::size_t>(k)]));
  }
  inst.n = p.counted ? std::uniform_int_distribution<int>(1, 3)(rng) : 1;
  inst.sensor = v.find("s");
  inst.action = v.find("a");
  return inst;
}

// Both directions on `lassos` random lassos over random instances; fails with the first few
// counterexamples, and when either verdict is too rare for the comparison to mean anything.
void differential(const MissionPattern& pattern, int lassos, unsigned seed) {
  SCOPED_TRACE(pattern.name);
  std::mt19937 rng(seed);
  const Vocabulary vocabulary = mission_vocabulary();
  std::map<std::string, Translation> compiled;
  int satisfied = 0, violated = 0, failures = 0;
  for (int i = 0; i < lassos && failures < 3; ++i) {
    PatternInstance inst = random_instance(rng, pattern, vocabulary);
    std::string sentence = pattern.sentence(inst);
    auto it = compiled.find(sentence);
    if (it == compiled.end())
      it = compiled.emplace(sentence, testing::translate_text(sentence, Grammar::Memory, false, vocabulary)).first;
    const Translation& tr = it->second;
    Lasso lasso = random_lasso(rng, vocabulary, inst);
    Ltl ltl = pattern.ltl(inst);
    bool by_template = holds(ltl, lasso) && (!pattern.also || pattern.also(lasso, inst));
    bool by_compiler = extendable(tr, lasso);
    (by_template ? satisfied : violated)++;
    if (by_template != by_compiler) {
      ++failures;
      ADD_FAILURE() << sentence << "\n  template " << to_text(ltl, tr.vocabulary.names()) << " is "
                    << (by_template ? "true" : "false") << " but the compiled formulas "
                    << (by_compiler ? "have" : "have no") << " run on the lasso\n  "
                    << to_text(lasso, tr.vocabulary);
    }
  }
  EXPECT_GE(satisfied, lassos / 50) << "too few lassos satisfy the template";
  EXPECT_GE(violated, lassos / 50) << "too few lassos violate the template";
  ::testing::Test::RecordProperty("satisfied", satisfied);
  ::testing::Test::RecordProperty("violated", violated);
}

// ---- the oracle itself, on lassos whose answers are known ----

class Oracle : public ::testing::Test {
 protected:
  Vocabulary v = mission_vocabulary();
  int kitchen = v.find("kitchen"), lab = v.find("lab"), s = v.find("s");
  Step at(int place, bool sensed = false) {
    Step st;
    st.place = place;
    st.props.assign(v.propositions().size(), false);
    st.props[static_cast<std::size_t>(s)] = sensed;
    return st;
  }
};

TEST_F(Oracle, TemporalOperatorsOnALasso) {
  Lasso l{{at(kitchen), at(lab)}, {at(-1), at(kitchen)}};  // kitchen lab (elsewhere kitchen)^w
  EXPECT_TRUE(holds(G(F(in(kitchen))), l));
  EXPECT_FALSE(holds(G(F(in(lab))), l));
  EXPECT_TRUE(holds(F(in(lab)), l));
  EXPECT_FALSE(holds(F(in(lab)), l, 2));
  EXPECT_TRUE(holds(X(in(lab)), l));
  EXPECT_TRUE(holds(U(l_not(in(lab)), in(lab)), l));
  EXPECT_FALSE(holds(U(l_not(in(lab)), in(lab)), l, 2));  // strong: lab never comes again
  EXPECT_TRUE(holds(W(l_not(in(lab)), in(lab)), l, 2));   // weak: never lab is fine
  EXPECT_FALSE(holds(G(l_not(in(lab))), l));
  EXPECT_TRUE(holds(F(G(l_not(in(lab)))), l));
}

TEST_F(Oracle, EntriesAreCountedOncePerArrivalAlsoWhereTheLoopCloses) {
  // (kitchen kitchen elsewhere)^w: one entry per turn, although kitchen holds twice a turn
  Lasso l{{}, {at(kitchen), at(kitchen), at(-1)}};
  EXPECT_TRUE(holds(G(F(entered(kitchen))), l));
  EXPECT_FALSE(holds(G(l_implies(in(kitchen), entered(kitchen))), l));
  // (kitchen)^w after a prefix in kitchen: entered once, at the start
  Lasso still{{at(kitchen)}, {at(kitchen)}};
  EXPECT_TRUE(holds(X(G(l_not(entered(kitchen)))), still));
  // the loop returns to kitchen from kitchen: no entry there, though its first reach is one
  Lasso back{{at(-1)}, {at(kitchen)}};
  EXPECT_TRUE(holds(X(entered(kitchen)), back));
  EXPECT_TRUE(holds(X(X(G(l_not(entered(kitchen))))), back));
}

TEST_F(Oracle, FairCountsAreCheckedOnEntries) {
  EXPECT_TRUE(entry_counts_within_one(Lasso{{}, {at(kitchen), at(kitchen), at(lab)}}, {kitchen, lab}, 1));
  EXPECT_FALSE(entry_counts_within_one(Lasso{{}, {at(kitchen), at(-1), at(kitchen), at(lab)}}, {kitchen, lab}, 1));
  // lab lab kitchen ... : lab ahead by one, then even; the first position is not counted
  EXPECT_TRUE(entry_counts_within_one(Lasso{{at(lab), at(-1), at(lab)}, {at(kitchen), at(lab)}}, {kitchen, lab}, 1));
  EXPECT_FALSE(entry_counts_within_one(Lasso{{at(lab), at(-1), at(lab)}, {at(kitchen), at(lab)}}, {kitchen, lab}, 0));
}

TEST_F(Oracle, ProductSearchFindsMemoriesAndRejectsRunsWithoutThem) {
  Translation visit = testing::translate_text("Visit lab.", Grammar::Memory, false, v);
  EXPECT_TRUE(extendable(visit, Lasso{{at(kitchen), at(lab)}, {at(kitchen)}}));
  EXPECT_FALSE(extendable(visit, Lasso{{at(kitchen)}, {at(kitchen)}}));
  EXPECT_FALSE(extendable(visit, Lasso{{at(lab)}, {at(kitchen)}})) << "standing in lab at the start is no visit";
  // A memory that must not repeat with the loop's period: set once in the prefix, true forever.
  Translation each = testing::translate_text("After each time you have sensed s, go to lab.", Grammar::Memory, false, v);
  EXPECT_FALSE(extendable(each, Lasso{{at(kitchen), at(kitchen, true)}, {at(kitchen)}}));
  EXPECT_TRUE(extendable(each, Lasso{{at(kitchen), at(kitchen, true)}, {at(kitchen), at(lab)}}));
}

// ---- the harness validated on Table I rows, which compile today ----

TEST(MeaningTableI, TemplatesAgreeWithTheCompiledFormulas) {
  unsigned seed = 21;
  for (const MissionPattern& p : testing::table1_patterns()) differential(p, kLassos, seed++);
}

// A control run: a template that is NOT the sentence's meaning must be caught.
TEST(MeaningTableI, ADifferentTemplateIsCaught) {
  for (MissionPattern p : testing::table1_patterns()) {
    auto original = p.ltl;
    p.ltl = [original](const PatternInstance& inst) { return l_and(original(inst), G(F(in(inst.places[0])))); };
    ::testing::TestPartResultArray failures;
    {
      ::testing::ScopedFakeTestPartResultReporter reporter(::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &failures);
      differential(p, 600, 7);
    }
    EXPECT_GT(failures.size(), 0) << p.name << ": a stronger template passed";
  }
}

// ---- the patterns of issue #21 ----

class MeaningPatterns : public ::testing::TestWithParam<std::string> {};

TEST_P(MeaningPatterns, TemplateHoldsExactlyWhenTheCompiledFormulasHaveARun) {
  for (const MissionPattern& p : testing::mission_patterns())
    if (p.name == GetParam()) return differential(p, kLassos, 2100);
  FAIL() << "no pattern " << GetParam();
}

// The patterns of issue #21 (every one of the catalogue's but visit, which is Table I's type 2 above,
// and global avoidance, which is a plain safety), with the bound delay also for a place.
const std::vector<std::string> kLanded = {
    "sequenced visit", "ordered visit", "strict ordered visit", "patrolling", "sequenced patrolling",
    "ordered patrolling", "strict ordered patrolling", "fair patrolling", "upper restricted avoidance",
    "lower restricted avoidance", "exact restricted avoidance", "future avoidance", "past avoidance", "wait",
    "instantaneous reaction", "bounded reaction", "delayed reaction", "prompt reaction", "fair visit", "bound delay",
    "bound delay (a place)"};
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(MeaningPatterns);
INSTANTIATE_TEST_SUITE_P(Landed, MeaningPatterns, ::testing::ValuesIn(kLanded),
                         [](const auto& param_info) {
                           std::string name;
                           for (char c : param_info.param) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return name;
                         });

}  // namespace
}  // namespace mnemo::english
