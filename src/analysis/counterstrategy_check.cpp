#include "analysis/counterstrategy_check.hpp"

#include <algorithm>
#include <functional>
#include <set>

#include "formula/formula.hpp"

namespace mnemo::analysis {

namespace {

struct Compiled {
  std::vector<CompiledFormula> env_init, sys_init, env_trans, sys_trans, env_live, sys_live;
};

std::vector<CompiledFormula> compile(const std::vector<Formula>& fs) {
  std::vector<CompiledFormula> out;
  for (const auto& f : fs) out.emplace_back(f);
  return out;
}

std::vector<CompiledFormula> compile(const Gr1Spec& spec, Part p) {
  std::vector<CompiledFormula> out;
  for (const auto& r : spec[p]) out.emplace_back(r.formula);
  return out;
}

bool all_hold(const std::vector<CompiledFormula>& fs, const std::vector<bool>& a, const std::vector<bool>& b) {
  for (const auto& f : fs)
    if (!f(a, b)) return false;
  return true;
}

// Every valuation of the `vars` positions of `base`, each passed to visit.
void each_assignment(std::vector<bool> base, const std::vector<int>& vars,
                     const std::function<void(const std::vector<bool>&)>& visit) {
  const std::size_t n = vars.size();
  for (unsigned long long m = 0; m < (1ULL << n); ++m) {
    for (std::size_t k = 0; k < n; ++k) base[static_cast<std::size_t>(vars[k])] = (m >> k) & 1;
    visit(base);
  }
}

std::string show(const std::vector<bool>& v) {
  std::string s;
  for (bool b : v) s += b ? '1' : '0';
  return s;
}

// Strongly connected components (Tarjan, iterative) of the graph restricted to the allowed edges.
std::vector<int> components(const std::vector<std::vector<int>>& succ, int& count) {
  const int n = static_cast<int>(succ.size());
  std::vector<int> comp(static_cast<std::size_t>(n), -1), low(static_cast<std::size_t>(n)), num(static_cast<std::size_t>(n), -1);
  std::vector<int> stack;
  std::vector<bool> on(static_cast<std::size_t>(n), false);
  int counter = 0;
  count = 0;
  for (int root = 0; root < n; ++root) {
    if (num[static_cast<std::size_t>(root)] >= 0) continue;
    std::vector<std::pair<int, std::size_t>> call{{root, 0}};
    num[static_cast<std::size_t>(root)] = low[static_cast<std::size_t>(root)] = counter++;
    stack.push_back(root);
    on[static_cast<std::size_t>(root)] = true;
    while (!call.empty()) {
      auto& [v, next] = call.back();
      const auto& out = succ[static_cast<std::size_t>(v)];
      if (next < out.size()) {
        int w = out[next++];
        if (num[static_cast<std::size_t>(w)] < 0) {
          num[static_cast<std::size_t>(w)] = low[static_cast<std::size_t>(w)] = counter++;
          stack.push_back(w);
          on[static_cast<std::size_t>(w)] = true;
          call.push_back({w, 0});
        } else if (on[static_cast<std::size_t>(w)]) {
          low[static_cast<std::size_t>(v)] = std::min(low[static_cast<std::size_t>(v)], num[static_cast<std::size_t>(w)]);
        }
        continue;
      }
      int done = v;
      call.pop_back();
      if (!call.empty())
        low[static_cast<std::size_t>(call.back().first)] =
            std::min(low[static_cast<std::size_t>(call.back().first)], low[static_cast<std::size_t>(done)]);
      if (low[static_cast<std::size_t>(done)] == num[static_cast<std::size_t>(done)]) {
        int w;
        do {
          w = stack.back();
          stack.pop_back();
          on[static_cast<std::size_t>(w)] = false;
          comp[static_cast<std::size_t>(w)] = count;
        } while (w != done);
        ++count;
      }
    }
  }
  return comp;
}

}  // namespace

CounterstrategyCheck check_counterstrategy(const Gr1Spec& spec, const Controller& cs, InitSemantics semantics) {
  auto fail = [](std::string why) { return CounterstrategyCheck{false, std::move(why)}; };
  const int n = spec.num_vars();
  // Columns of the automaton for each variable of the specification.
  std::vector<int> column(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    auto c = cs.column(spec.variables[static_cast<std::size_t>(k)].name);
    if (!c) return fail("the counterstrategy has no column '" + spec.variables[static_cast<std::size_t>(k)].name + "'");
    column[static_cast<std::size_t>(k)] = *c;
  }
  std::vector<std::vector<bool>> val;
  for (const auto& s : cs.states) {
    std::vector<bool> v(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) v[static_cast<std::size_t>(k)] = s.valuation.at(static_cast<std::size_t>(column[static_cast<std::size_t>(k)]));
    val.push_back(std::move(v));
  }
  const Compiled f{compile(spec, Part::EnvInit),  compile(spec, Part::SysInit),
                   compile(spec, Part::EnvTrans), compile(spec, Part::SysTrans),
                   compile(spec.livenesses(Part::EnvLiveness)), compile(spec.livenesses(Part::SysLiveness))};
  const std::vector<int> inputs = spec.inputs(), outputs = spec.outputs();
  const std::vector<bool> none(static_cast<std::size_t>(n), false);
  auto same_inputs = [&](const std::vector<bool>& a, const std::vector<bool>& b) {
    return std::all_of(inputs.begin(), inputs.end(), [&](int k) { return a[static_cast<std::size_t>(k)] == b[static_cast<std::size_t>(k)]; });
  };

  // Initial states.
  if (cs.initial.empty()) {
    bool stuck_start = false;
    each_assignment(none, inputs, [&](const std::vector<bool>& x) {
      if (stuck_start || !all_hold(f.env_init, x, none)) return;
      bool some = false;
      each_assignment(x, outputs, [&](const std::vector<bool>& v) { some = some || all_hold(f.sys_init, v, none); });
      stuck_start = !some;
    });
    if (!stuck_start || semantics == InitSemantics::Robotics)
      return fail("no initial state, though the system has an allowed start");
  }
  for (int s : cs.initial) {
    const auto& v = val[static_cast<std::size_t>(s)];
    if (!all_hold(f.env_init, v, none) || !all_hold(f.sys_init, v, none))
      return fail("initial state " + std::to_string(s) + " breaks an initial condition");
    if (!same_inputs(v, val[static_cast<std::size_t>(cs.initial.front())]))
      return fail("initial states with different inputs");
  }
  if (semantics == InitSemantics::Standard && !cs.initial.empty()) {
    std::set<std::vector<bool>> starts;
    for (int s : cs.initial) starts.insert(val[static_cast<std::size_t>(s)]);
    bool complete = true;
    each_assignment(val[static_cast<std::size_t>(cs.initial.front())], outputs, [&](const std::vector<bool>& v) {
      if (all_hold(f.sys_init, v, none) && !starts.count(v)) complete = false;
    });
    if (!complete) return fail("an allowed initial output of the system is missing from the initial states");
  }

  // Reachable part.
  std::vector<bool> reachable(cs.states.size(), false);
  std::vector<int> todo(cs.initial.begin(), cs.initial.end());
  for (int s : todo) reachable[static_cast<std::size_t>(s)] = true;
  while (!todo.empty()) {
    int s = todo.back();
    todo.pop_back();
    for (int t : cs.states[static_cast<std::size_t>(s)].successors)
      if (!reachable[static_cast<std::size_t>(t)]) {
        reachable[static_cast<std::size_t>(t)] = true;
        todo.push_back(t);
      }
  }

  // Moves.
  for (std::size_t s = 0; s < cs.states.size(); ++s) {
    if (!reachable[s]) continue;
    const auto& v = val[s];
    const auto& succ = cs.states[s].successors;
    const std::string at = "state " + std::to_string(s) + " <" + show(v) + ">";
    if (succ.empty()) {
      bool stuck_possible = false;
      each_assignment(v, inputs, [&](const std::vector<bool>& x) {
        if (stuck_possible || !all_hold(f.env_trans, v, x)) return;
        bool some = false;
        each_assignment(x, outputs, [&](const std::vector<bool>& w) { some = some || all_hold(f.sys_trans, v, w); });
        stuck_possible = !some;
      });
      if (!stuck_possible) return fail(at + " is a dead end, though the system always has a move there");
      continue;
    }
    std::set<std::vector<bool>> answers;
    for (int t : succ) {
      const auto& w = val[static_cast<std::size_t>(t)];
      if (!same_inputs(w, val[static_cast<std::size_t>(succ.front())])) return fail(at + ": successors with different inputs");
      if (!all_hold(f.env_trans, v, w)) return fail(at + ": the environment's move breaks its safety");
      if (!all_hold(f.sys_trans, v, w)) return fail(at + ": a successor breaks the system's safety");
      answers.insert(w);
    }
    bool complete = true;
    each_assignment(val[static_cast<std::size_t>(succ.front())], outputs, [&](const std::vector<bool>& w) {
      if (all_hold(f.sys_trans, v, w) && !answers.count(w)) complete = false;
    });
    if (!complete) return fail(at + ": an answer the system's safety allows is not covered");
  }

  // Infinite plays: no reachable cycle avoids an environment liveness; no reachable component
  // meets every system liveness.
  auto restricted = [&](const std::function<bool(std::size_t, int)>& keep_edge) {
    std::vector<std::vector<int>> g(cs.states.size());
    for (std::size_t s = 0; s < cs.states.size(); ++s)
      if (reachable[s])
        for (int t : cs.states[s].successors)
          if (keep_edge(s, t)) g[s].push_back(t);
    return g;
  };
  auto has_cycle = [&](const std::vector<std::vector<int>>& g, std::vector<int>& comp, int& count) {
    comp = components(g, count);
    for (std::size_t s = 0; s < g.size(); ++s)
      for (int t : g[s])
        if (comp[s] == comp[static_cast<std::size_t>(t)]) return true;
    return false;
  };
  for (std::size_t i = 0; i < f.env_live.size(); ++i) {
    auto g = restricted([&](std::size_t s, int t) { return !f.env_live[i](val[s], val[static_cast<std::size_t>(t)]); });
    std::vector<int> comp;
    int count = 0;
    if (has_cycle(g, comp, count))
      return fail("a play of the counterstrategy keeps environment liveness " + std::to_string(i) + " false for ever");
  }
  auto g = restricted([](std::size_t, int) { return true; });
  int count = 0;
  std::vector<int> comp = components(g, count);
  std::vector<std::vector<bool>> met(static_cast<std::size_t>(count), std::vector<bool>(f.sys_live.size(), false));
  for (std::size_t s = 0; s < g.size(); ++s)
    for (int t : g[s])
      if (comp[s] == comp[static_cast<std::size_t>(t)])
        for (std::size_t j = 0; j < f.sys_live.size(); ++j)
          if (f.sys_live[j](val[s], val[static_cast<std::size_t>(t)])) met[static_cast<std::size_t>(comp[s])][j] = true;
  for (int c = 0; c < count; ++c)
    if (std::all_of(met[static_cast<std::size_t>(c)].begin(), met[static_cast<std::size_t>(c)].end(), [](bool b) { return b; })) {
      // Only a component with an internal edge can carry an infinite play.
      bool internal = false;
      for (std::size_t s = 0; s < g.size() && !internal; ++s)
        for (int t : g[s])
          if (comp[s] == c && comp[static_cast<std::size_t>(t)] == c) internal = true;
      if (internal) return fail("a play of the counterstrategy meets every system liveness again and again");
    }
  return {};
}

}  // namespace mnemo::analysis
