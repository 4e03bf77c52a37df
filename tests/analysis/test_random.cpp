// Random specifications from the explicit generator, judged by the explicit oracle (no BDDs):
//   - unrealizable: the core alone is unrealizable and removing any one of its sentences makes it
//     realizable; the counterstrategy is checked explicitly (counterstrategy_check.hpp): every play
//     keeps the environment's assumptions and breaks a system safety or keeps a liveness false;
//   - the told play (best_play.hpp) is a real play, checked explicitly (play_check.hpp): legal for
//     both players, a path of the counterstrategy (or, for sys-liveness-unsat, of a passive
//     environment) ending in a dead end or in a loop that keeps the named goal false;
//   - realizable: never reported unrealizable, and no counterstrategy (LTLMoP #11 printed both
//     "realizable" and "goal unrealizable"); at most an environment-side warning.
#include <gtest/gtest.h>

#include <random>

#include "analysis/counterstrategy_check.hpp"
#include "analysis/explain.hpp"
#include "analysis/play.hpp"
#include "analysis/play_check.hpp"
#include "explicit/explicit.hpp"

namespace mnemo::analysis {
namespace {

bool oracle(const Problem& p, const std::vector<bool>& keep) {
  return explicit_realizable(restrict_to(p, keep), p.semantics);
}

int mutations_checked = 0;
int plays_checked = 0;

void run(InitSemantics semantics, std::uint64_t seed, int count, int& unrealizable_seen) {
  std::mt19937_64 rng(seed);
  RandomSpecShape shape;
  shape.inputs = 2;
  shape.outputs = 2;
  shape.max_requirements = 3;
  shape.max_depth = 3;
  for (int n = 0; n < count; ++n) {
    Problem p = problem_from_slugsin(random_spec(rng, shape), semantics);
    SCOPED_TRACE("spec " + std::to_string(n));
    const std::vector<bool> all(p.sentences.size(), true);
    const bool realizable = oracle(p, all);
    Explanation e = explain(p);
    ASSERT_EQ(e.classification.realizable, realizable) << cause_id(e.classification.cause);
    if (realizable) {
      EXPECT_FALSE(e.counterstrategy);
      EXPECT_TRUE(e.classification.cause == Cause::None || is_environment_side(e.classification.cause))
          << cause_id(e.classification.cause);
      EXPECT_EQ(explanation_text(p, e).find("unrealizable"), std::string::npos);
      continue;
    }
    ++unrealizable_seen;
    ASSERT_FALSE(is_environment_side(e.classification.cause));
    ASSERT_TRUE(e.core);
    std::vector<bool> keep(p.sentences.size(), false);
    for (int s : e.core->sentences) keep[static_cast<std::size_t>(s)] = true;
    EXPECT_FALSE(oracle(p, keep)) << "the core alone is realizable";
    for (int s : e.core->sentences) {
      keep[static_cast<std::size_t>(s)] = false;
      EXPECT_TRUE(oracle(p, keep)) << "the core without sentence " << s << " is still unrealizable";
      keep[static_cast<std::size_t>(s)] = true;
    }
    ASSERT_TRUE(e.counterstrategy);
    EXPECT_FALSE(e.counterstrategy->truncated);
    CounterstrategyCheck check = check_counterstrategy(p.spec, e.counterstrategy->automaton, semantics);
    EXPECT_TRUE(check.ok) << check.problem;
    EXPECT_FALSE(e.play.empty());
    ASSERT_TRUE(e.best_play);
    const PlayCheck play_check = check_play(p.spec, *e.best_play,
                                            e.best_play->passive ? nullptr : &e.counterstrategy->automaton, named_goal(*e.best_play), semantics);
    EXPECT_TRUE(play_check.ok) << play_check.problem << "\n" << explanation_text(p, e);
    EXPECT_TRUE(e.best_play->no_start || e.best_play->dead_end || e.best_play->loop_start >= 0) << explanation_text(p, e);
    ++plays_checked;
    // The checker is not a rubber stamp: dropping one of several answers of the system is caught.
    Controller mutated = e.counterstrategy->automaton;
    for (auto& state : mutated.states)
      if (state.successors.size() >= 2) {
        state.successors.pop_back();
        ++mutations_checked;
        EXPECT_FALSE(check_counterstrategy(p.spec, mutated, semantics).ok);
        break;
      }
  }
}

TEST(AnalysisRandom, StandardSemantics) {
  int unrealizable = 0;
  run(InitSemantics::Standard, 20261213, 250, unrealizable);
  EXPECT_GT(unrealizable, 25);  // the generator does give unrealizable specifications
}

TEST(AnalysisRandom, RoboticsSemantics) {
  int unrealizable = 0;
  run(InitSemantics::Robotics, 5, 250, unrealizable);
  EXPECT_GT(unrealizable, 25);
  EXPECT_GT(mutations_checked, 0);
  EXPECT_GT(plays_checked, 0);
}

}  // namespace
}  // namespace mnemo::analysis
