// An explicit-state GR(1) game over every valuation of a small Problem, without BDDs: the oracle the
// analysis tests compare the symbolic checks with (tests/analysis/test_checks_oracle.cpp,
// test_repair.cpp). States are bit vectors (bit k is variable k), pairs are v * size + w; the
// requirements of the kept sentences are evaluated on every state or pair (formula/formula.hpp).
#pragma once

#include <array>
#include <vector>

#include "analysis/checks/well_separation.hpp"
#include "analysis/problem.hpp"
#include "formula/formula.hpp"

namespace mnemo::analysis::explicit_oracle {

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

inline Separation explicit_separation(const Game& g) {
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
}  // namespace mnemo::analysis::explicit_oracle
