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

namespace mnemo::analysis {
namespace {

using States = std::vector<char>;  // by state: bit k is variable k
using Pairs = std::vector<char>;   // by v * size + w

// Every requirement of a problem evaluated on every state (initial conditions) or pair.
struct Tables {
  int inputs = 0, outputs = 0;
  std::size_t size = 0;
  std::array<std::vector<std::vector<char>>, 6> of;  // per part, per requirement

  explicit Tables(const Problem& p) {
    inputs = static_cast<int>(p.spec.inputs().size());
    outputs = p.spec.num_vars() - inputs;
    size = std::size_t{1} << p.spec.num_vars();
    std::vector<std::vector<bool>> valuation(size);
    for (std::size_t s = 0; s < size; ++s)
      for (int k = 0; k < p.spec.num_vars(); ++k) valuation[s].push_back(((s >> k) & 1) != 0);
    for (std::size_t k = 0; k < kAllParts.size(); ++k) {
      const bool on_states = kAllParts[k] == Part::EnvInit || kAllParts[k] == Part::SysInit;
      for (const Requirement& r : p.spec.parts[k]) {
        CompiledFormula f(r.formula);
        std::vector<char> t(on_states ? size : size * size);
        for (std::size_t v = 0; v < size; ++v)
          if (on_states) {
            t[v] = f(valuation[v], valuation[v]);
          } else {
            for (std::size_t w = 0; w < size; ++w) t[v * size + w] = f(valuation[v], valuation[w]);
          }
        of[k].push_back(std::move(t));
      }
    }
  }
};

// The explicit game of the requirements whose sentence `keep` keeps.
struct Game {
  std::size_t size = 0, inputs = 0, outputs = 0;
  int num_inputs = 0;
  States env_init, sys_init;
  Pairs env_trans, sys_trans;
  std::vector<Pairs> env_live, sys_live;

  Game(const Problem& p, const Tables& t, const std::vector<bool>& keep) {
    size = t.size;
    num_inputs = t.inputs;
    inputs = std::size_t{1} << t.inputs;
    outputs = std::size_t{1} << t.outputs;
    auto conj = [&](Part part, std::size_t n) {
      std::vector<char> c(n, 1);
      const auto k = static_cast<std::size_t>(part);
      for (std::size_t q = 0; q < p.spec.parts[k].size(); ++q)
        if (keep[static_cast<std::size_t>(p.spec.parts[k][q].origin)])
          for (std::size_t i = 0; i < n; ++i) c[i] = c[i] && t.of[k][q][i];
      return c;
    };
    auto goals = [&](Part part) {
      std::vector<Pairs> out;
      const auto k = static_cast<std::size_t>(part);
      for (std::size_t q = 0; q < p.spec.parts[k].size(); ++q)
        if (keep[static_cast<std::size_t>(p.spec.parts[k][q].origin)]) out.push_back(t.of[k][q]);
      if (out.empty()) out.push_back(Pairs(size * size, 1));
      return out;
    };
    env_init = conj(Part::EnvInit, size);
    sys_init = conj(Part::SysInit, size);
    env_trans = conj(Part::EnvTrans, size * size);
    sys_trans = conj(Part::SysTrans, size * size);
    env_live = goals(Part::EnvLiveness);
    sys_live = goals(Part::SysLiveness);
  }

  std::size_t state(std::size_t x, std::size_t y) const { return x | (y << num_inputs); }
  bool step(std::size_t v, std::size_t w) const { return env_trans[v * size + w] && sys_trans[v * size + w]; }

  // The system forces a transition into target: for every next input rho_e allows, some next output.
  template <class Target>
  States cpre(Target target) const {
    States r(size, 0);
    for (std::size_t v = 0; v < size; ++v) {
      bool all = true;
      for (std::size_t x = 0; x < inputs && all; ++x) {
        if (!env_trans[v * size + state(x, 0)]) continue;
        bool some = false;
        for (std::size_t y = 0; y < outputs && !some; ++y) {
          std::size_t w = state(x, y);
          some = sys_trans[v * size + w] && target(v, w);
        }
        all = some;
      }
      r[v] = all;
    }
    return r;
  }
  // The environment forces it: some next input rho_e allows, whatever next output rho_s allows.
  template <class Target>
  States epre(Target target) const {
    States r(size, 0);
    for (std::size_t v = 0; v < size; ++v) {
      bool some = false;
      for (std::size_t x = 0; x < inputs && !some; ++x) {
        if (!env_trans[v * size + state(x, 0)]) continue;
        bool all = true;
        for (std::size_t y = 0; y < outputs && all; ++y) {
          std::size_t w = state(x, y);
          all = !sys_trans[v * size + w] || target(v, w);
        }
        some = all;
      }
      r[v] = some;
    }
    return r;
  }

  // nu Z. /\_j mu Y. \/_i nu X. cpre(J_j & Z' | Y' | !J^e_i & X'): Piterman, Pnueli and Sa'ar.
  States system_winning() const {
    States z(size, 1);
    for (;;) {
      States next_z(size, 1);
      for (const Pairs& goal : sys_live) {
        States y(size, 0);
        for (;;) {
          States next_y(size, 0);
          for (const Pairs& assumption : env_live) {
            States x(size, 1);
            for (;;) {
              States nx = cpre([&](std::size_t v, std::size_t w) {
                std::size_t e = v * size + w;
                return (goal[e] && z[w]) || y[w] || (!assumption[e] && x[w]);
              });
              if (nx == x) break;
              x = nx;
            }
            for (std::size_t s = 0; s < size; ++s) next_y[s] = next_y[s] || x[s];
          }
          if (next_y == y) break;
          y = next_y;
        }
        for (std::size_t s = 0; s < size; ++s) next_z[s] = next_z[s] && y[s];
      }
      if (next_z == z) return z;
      z = next_z;
    }
  }

  // nu Z. /\_i mu Y. pre(J_i & Z' | Y'), for pre the environment's epre or a path along `edge`.
  template <class Pre>
  States buchi(const std::vector<Pairs>& fairness, Pre pre) const {
    States z(size, 1);
    for (;;) {
      States next_z = z;
      for (const Pairs& f : fairness) {
        States y(size, 0);
        for (;;) {
          States ny = pre([&](std::size_t v, std::size_t w) { return (f[v * size + w] && next_z[w]) || y[w]; });
          if (ny == y) break;
          y = ny;
        }
        for (std::size_t s = 0; s < size; ++s) next_z[s] = next_z[s] && y[s];
      }
      if (next_z == z) return z;
      z = next_z;
    }
  }

  States env_winning() const {
    return buchi(env_live, [&](auto target) { return epre(target); });
  }
  States fair(const std::vector<Pairs>& fairness, const Pairs& edges) const {
    return buchi(fairness, [&](auto target) {
      States r(size, 0);
      for (std::size_t v = 0; v < size; ++v)
        for (std::size_t w = 0; w < size && !r[v]; ++w) r[v] = edges[v * size + w] && target(v, w);
      return r;
    });
  }
  States live() const {
    States x(size, 1);
    for (;;) {
      States nx(size, 0);
      for (std::size_t v = 0; v < size; ++v)
        for (std::size_t w = 0; w < size && !nx[v]; ++w) nx[v] = step(v, w) && x[w];
      if (nx == x) return x;
      x = nx;
    }
  }
  States reachable(const States& within) const {
    States r(size, 0);
    std::vector<std::size_t> todo;
    for (std::size_t s = 0; s < size; ++s)
      if (env_init[s] && sys_init[s] && within[s]) {
        r[s] = 1;
        todo.push_back(s);
      }
    while (!todo.empty()) {
      std::size_t v = todo.back();
      todo.pop_back();
      for (std::size_t w = 0; w < size; ++w)
        if (!r[w] && within[w] && step(v, w)) {
          r[w] = 1;
          todo.push_back(w);
        }
    }
    return r;
  }
  bool realizable(const States& z, InitSemantics semantics) const {
    for (std::size_t x = 0; x < inputs; ++x) {
      if (!env_init[state(x, 0)]) continue;
      bool some = false, all = true;
      for (std::size_t y = 0; y < outputs; ++y) {
        std::size_t s = state(x, y);
        if (!sys_init[s]) continue;
        some = some || z[s];
        all = all && z[s];
      }
      if (semantics == InitSemantics::Standard ? !some : !all) return false;
    }
    return true;
  }
};

Separation explicit_separation(const Game& g) {
  const States we = g.env_winning();
  bool any_init = false;
  for (std::size_t s = 0; s < g.size; ++s) {
    if (!g.env_init[s] || !g.sys_init[s]) continue;
    any_init = true;
    if (!we[s]) return Separation::FromStart;
  }
  if (!any_init) return Separation::WellSeparated;
  const States r = g.reachable(States(g.size, 1));
  for (std::size_t s = 0; s < g.size; ++s)
    if (r[s] && !we[s]) return Separation::FromReachable;
  return Separation::WellSeparated;
}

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
