// The game checks against an explicit-state oracle (issue 19): on a few hundred small random
// .slugsin specifications (explicit/random_spec.cpp), well-separation and vacuity computed here by
// brute force over all states and state pairs, without BDDs, agree with the symbolic checks:
//   - well-separation: the environment's winning region (it keeps its safety and every liveness
//     against every move of the system) misses an initial state, or a state reachable while both
//     keep their safeties; and the named core is itself still not well-separated;
//   - vacuity (a): realizable, and without the sentence the same verdict, winning states, winning
//     initial states and moves within the winning states, and every fair run of the others meets
//     each of its goals; (b): some guard of the sentence holds on no initial state (initial
//     conditions) or no step of a run that keeps both safeties without it.
#include <gtest/gtest.h>

#include <random>

#include "analysis/checks/game_support.hpp"
#include "analysis/checks/vacuity.hpp"
#include "analysis/checks/well_separation.hpp"
#include "explicit/explicit.hpp"
#include "explicit_game.hpp"

namespace mnemo::analysis {
namespace {

using namespace explicit_oracle;

std::vector<bool> all_but(const Problem& p, int s) {
  std::vector<bool> keep(p.sentences.size(), true);
  keep[static_cast<std::size_t>(s)] = false;
  return keep;
}

bool explicit_never_triggered(const Problem& p, const Tables& t, int s) {
  const Game g(p, t, all_but(p, s));
  const States live = g.live();
  const States reach = g.reachable(live);
  bool any = false;
  for (std::size_t k = 0; k < kAllParts.size(); ++k) {
    const bool initial = kAllParts[k] == Part::EnvInit || kAllParts[k] == Part::SysInit;
    for (const Requirement& r : p.spec.parts[k]) {
      if (r.origin != s) continue;
      for (const Formula& c : top_level_conjuncts(r.formula)) {
        if (c->op != Op::Implies) continue;
        any = true;
        CompiledFormula cond(c->lhs);
        std::vector<bool> cur(static_cast<std::size_t>(p.spec.num_vars())), nxt(cur.size());
        auto valuation = [&](std::size_t st, std::vector<bool>& out) {
          for (std::size_t b = 0; b < out.size(); ++b) out[b] = ((st >> b) & 1) != 0;
        };
        for (std::size_t v = 0; v < g.size; ++v) {
          if (!reach[v]) continue;  // reach = initial & live, closed under steps into live
          valuation(v, cur);
          if (initial) {
            if (g.env_init[v] && g.sys_init[v] && cond(cur, cur)) return false;
            continue;
          }
          for (std::size_t w = 0; w < g.size; ++w) {
            if (!g.step(v, w) || !live[w]) continue;
            valuation(w, nxt);
            if (cond(cur, nxt)) return false;
          }
        }
      }
    }
  }
  return any;
}

bool explicit_implied(const Problem& p, const Tables& t, int s, const Game& whole, const States& z_whole) {
  const Game g(p, t, all_but(p, s));
  const States z = g.system_winning();
  if (z != z_whole || !g.realizable(z, p.semantics)) return false;
  for (std::size_t v = 0; v < g.size; ++v) {
    if ((g.env_init[v] && g.sys_init[v] && z[v]) != (whole.env_init[v] && whole.sys_init[v] && z_whole[v])) return false;
    if (!z[v]) continue;
    for (std::size_t w = 0; w < g.size; ++w)
      if (z[w] && g.env_trans[v * g.size + w] && g.sys_trans[v * g.size + w] != whole.sys_trans[v * g.size + w]) return false;
  }
  // Every fair run of the others meets each goal of s: no reachable fair cycle avoids it.
  const States reach = g.reachable(States(g.size, 1));
  std::vector<Pairs> fairness = g.env_live;
  fairness.insert(fairness.end(), g.sys_live.begin(), g.sys_live.end());
  const auto k = static_cast<std::size_t>(Part::SysLiveness);
  for (std::size_t q = 0; q < p.spec.parts[k].size(); ++q) {
    if (p.spec.parts[k][q].origin != s) continue;
    Pairs edges(g.size * g.size, 0);
    for (std::size_t v = 0; v < g.size; ++v)
      for (std::size_t w = 0; w < g.size; ++w)
        edges[v * g.size + w] = reach[v] && reach[w] && g.step(v, w) && !t.of[k][q][v * g.size + w];
    const States f = g.fair(fairness, edges);
    for (std::size_t v = 0; v < g.size; ++v)
      if (reach[v] && f[v]) return false;
  }
  return true;
}

struct Counts {
  int specs = 0, not_separated = 0, core_not_minimal = 0, from_start = 0, implied = 0, never_triggered = 0;
};

void run(InitSemantics semantics, std::uint64_t seed, int count, Counts& seen) {
  std::mt19937_64 rng(seed);
  for (int n = 0; n < count; ++n) {
    RandomSpecShape shape;
    shape.inputs = std::uniform_int_distribution<int>(1, 2)(rng);
    shape.outputs = std::uniform_int_distribution<int>(1, n % 2 == 1 ? 2 : 3)(rng);
    shape.max_requirements = 3;
    shape.max_depth = 3;
    Gr1Spec spec = random_spec(rng, shape);
    if (n % 2 == 1) {
      // Most random specifications lose the environment's side from an initial state already. The
      // "from a reachable state" case, in half of them: the assumptions only bind once `armed`,
      // which the robot may turn on only when the environment says g (and may keep on).
      const int g = spec.add_variable("g", Owner::Env);
      const int armed = spec.add_variable("armed", Owner::Sys);
      for (Part part : {Part::EnvTrans, Part::EnvLiveness})
        for (Requirement& r : spec[part]) r.formula = f_implies(f_atom(armed), r.formula);
      spec[Part::SysInit].push_back({f_not(f_atom(armed)), SourceLocation{"random", 100, 0, 1, {}}, -1});
      spec[Part::SysTrans].push_back({f_implies(f_atom(armed, true), f_or(f_atom(armed), f_atom(g, true))),
                                      SourceLocation{"random", 101, 0, 1, {}}, -1});
    }
    Problem p = problem_from_slugsin(std::move(spec), semantics);
    SCOPED_TRACE("spec " + std::to_string(n));
    ++seen.specs;
    const Tables t(p);
    const std::vector<bool> all(p.sentences.size(), true);
    const Game whole(p, t, all);

    SentenceGame sg(p);  // one BuDDy manager for both analyses (its set-up is most of their cost)
    const Separation expected = explicit_separation(whole);
    const SeparationVerdict verdict = well_separation(sg);
    ASSERT_EQ(verdict.separation, expected);
    if (expected != Separation::WellSeparated) {
      ++seen.not_separated;
      seen.from_start += expected == Separation::FromStart;
      // The named assumptions, with every sentence of the robot's, are still not well-separated,
      // and without any one of them they are (a 1-minimal core).
      const std::vector<bool> assumption = sentences_of(p, Side::Environment);
      std::vector<bool> keep(p.sentences.size(), true);
      for (std::size_t s = 0; s < keep.size(); ++s) keep[s] = !assumption[s];
      for (int s : verdict.core) keep[static_cast<std::size_t>(s)] = true;
      EXPECT_NE(explicit_separation(Game(p, t, keep)), Separation::WellSeparated);
      for (int s : verdict.core) {
        keep[static_cast<std::size_t>(s)] = false;
        if (explicit_separation(Game(p, t, keep)) != Separation::WellSeparated) ++seen.core_not_minimal;
        keep[static_cast<std::size_t>(s)] = true;
      }
    }

    const Vacuity v = vacuity(sg);
    const States z = whole.system_winning();
    const bool realizable = whole.realizable(z, semantics);
    std::vector<bool> system(p.sentences.size(), false), environment(p.sentences.size(), false);
    for (Part part : kAllParts)
      for (const Requirement& r : p.spec[part])
        (part == Part::EnvInit || part == Part::EnvTrans || part == Part::EnvLiveness ? environment : system)
            [static_cast<std::size_t>(r.origin)] = true;
    for (int s = 0; s < p.num_sentences(); ++s) {
      const auto k = static_cast<std::size_t>(s);
      const bool never = explicit_never_triggered(p, t, s);
      EXPECT_EQ(v.never_triggered[k], never) << "sentence " << s;
      const bool implied = realizable && system[k] && !environment[k] && !never && explicit_implied(p, t, s, whole, z);
      EXPECT_EQ(v.implied[k], implied) << "sentence " << s;
      seen.never_triggered += never;
      seen.implied += implied;
      // Implied: the project's own explicit oracle agrees that the verdict does not change.
      if (implied) {
        EXPECT_TRUE(explicit_realizable(restrict_to(p, all_but(p, s)), semantics));
      }
    }
  }
}

TEST(ChecksOracle, StandardSemantics) {
  Counts seen;
  run(InitSemantics::Standard, 20261217, 150, seen);
  std::cout << "specs " << seen.specs << ", not well-separated " << seen.not_separated << " (" << seen.from_start
            << " from the start), sentences implied " << seen.implied << ", never triggered " << seen.never_triggered
            << ", core sentences not needed " << seen.core_not_minimal << "\n";
  // The generator gives every case, so agreement is not agreement on nothing.
  EXPECT_GT(seen.not_separated, 10);
  EXPECT_GT(seen.not_separated - seen.from_start, 5);
  EXPECT_EQ(seen.core_not_minimal, 0);
  EXPECT_GT(seen.implied, 10);
  EXPECT_GT(seen.never_triggered, 5);
}

TEST(ChecksOracle, RoboticsSemantics) {
  Counts seen;
  run(InitSemantics::Robotics, 7, 100, seen);
  std::cout << "specs " << seen.specs << ", not well-separated " << seen.not_separated << " (" << seen.from_start
            << " from the start), sentences implied " << seen.implied << ", never triggered " << seen.never_triggered
            << ", core sentences not needed " << seen.core_not_minimal << "\n";
  EXPECT_GT(seen.not_separated, 5);
  EXPECT_GT(seen.implied, 5);
  EXPECT_EQ(seen.core_not_minimal, 0);
}

}  // namespace
}  // namespace mnemo::analysis
