// The controller verifier: an explicit check that a controller implements a GR(1) specification,
// in the order a reader would check it by hand (initial states, safety on every edge, a successor for
// every allowed next input, no fair cycle that starves a system liveness), naming the first violation.
#include "explicit/cover_search.hpp"
#include "explicit/explicit.hpp"
#include "explicit/fair_cycles.hpp"

namespace mnemo {

namespace {

// The controller seen through the specification: each state's valuation of the spec's variables.
struct Model {
  const Gr1Spec& spec;
  const Controller& controller;
  std::vector<std::vector<bool>> valuation;  // per state, indexed like spec.variables
  std::vector<int> roots;                    // the claimed initial states, else every state

  int size() const { return static_cast<int>(valuation.size()); }
  const std::vector<bool>& at(int s) const { return valuation[static_cast<std::size_t>(s)]; }
  const std::vector<int>& successors(int s) const { return controller.states[static_cast<std::size_t>(s)].successors; }

  std::string state(int s) const {
    std::string r = "state " + std::to_string(s) + " (";
    for (int k = 0; k < spec.num_vars(); ++k) {
      if (k) r += ' ';
      if (!at(s)[static_cast<std::size_t>(k)]) r += '!';
      r += spec.variables[static_cast<std::size_t>(k)].name;
    }
    return r + ")";
  }
};

Model project(const Gr1Spec& spec, const Controller& c) {
  Model m{spec, c, {}, {}};
  std::vector<int> column;
  for (const Variable& v : spec.variables) {
    std::optional<int> k = c.column(v.name);
    if (!k) {
      std::vector<std::string> notes;
      std::string near = closest_name(v.name, c.variables);
      if (!near.empty()) notes.push_back("did you mean '" + near + "'?");
      std::string columns;
      for (const std::string& name : c.variables) {
        if (!columns.empty()) columns += ", ";
        columns += name;
      }
      notes.push_back("the controller's columns are: " + (columns.empty() ? std::string("(none)") : columns));
      throw InputError(SourceLocation{}, "the controller has no column for the specification's " +
                                             std::string(v.owner == Owner::Env ? "input" : "output") + " '" +
                                             v.name + "'",
                       notes);
    }
    column.push_back(*k);
  }
  for (std::size_t s = 0; s < c.states.size(); ++s) {
    const ControllerState& st = c.states[s];
    if (st.valuation.size() != c.variables.size())
      throw InputError(SourceLocation{}, "controller state " + std::to_string(s) + " has " +
                                             std::to_string(st.valuation.size()) + " values for " +
                                             std::to_string(c.variables.size()) + " columns");
    for (int w : st.successors)
      if (w < 0 || static_cast<std::size_t>(w) >= c.states.size())
        throw InputError(SourceLocation{}, "controller state " + std::to_string(s) + " has a successor " +
                                               std::to_string(w) + " that is not a state");
    std::vector<bool> v;
    for (int k : column) v.push_back(st.valuation[static_cast<std::size_t>(k)]);
    m.valuation.push_back(std::move(v));
  }
  for (int s : c.initial)
    if (s < 0 || static_cast<std::size_t>(s) >= c.states.size())
      throw InputError(SourceLocation{}, "the controller's initial state " + std::to_string(s) + " is not a state");
  m.roots = c.initial;
  if (m.roots.empty())
    for (int s = 0; s < m.size(); ++s) m.roots.push_back(s);
  return m;
}

std::string requirement(const Gr1Spec& spec, Part p, const Requirement& r) {
  std::string text = to_infix(r.formula, spec.names());
  if (text.size() > 160) text = text.substr(0, 157) + "...";
  std::string where;
  if (r.where.line > 0) where = " at " + (r.where.file.empty() ? "line " : r.where.file + ":") + std::to_string(r.where.line);
  return std::string("the ") + section_name(p) + " requirement" + where + " `" + text + "`";
}

// The first requirement of part p false on (current, next), if any.
const Requirement* first_false(const Gr1Spec& spec, Part p, const std::vector<bool>& current, const std::vector<bool>& next) {
  for (const Requirement& r : spec[p])
    if (!evaluate(r.formula, current, next)) return &r;
  return nullptr;
}

PartialValuation known(const std::vector<bool>& v) {
  PartialValuation r;
  for (bool b : v) r.push_back(b ? Truth::True : Truth::False);
  return r;
}

std::string assignment_text(const Gr1Spec& spec, const std::vector<CoverQuery::Free>& free, const std::vector<bool>& value) {
  std::string r;
  for (std::size_t i = 0; i < free.size(); ++i) {
    if (i) r += ' ';
    if (!value[i]) r += '!';
    r += spec.variables[static_cast<std::size_t>(free[i].var)].name;
  }
  return r.empty() ? "(no inputs)" : r;
}

std::optional<std::string> check_initial_states(const Model& m, InitSemantics semantics) {
  const Gr1Spec& spec = m.spec;
  for (int s : m.controller.initial)
    for (Part p : {Part::EnvInit, Part::SysInit})
      if (const Requirement* r = first_false(spec, p, m.at(s), m.at(s)))
        return "initial " + m.state(s) + " violates " + requirement(spec, p, *r);

  const Formula env_init = spec.conjunction(Part::EnvInit), sys_init = spec.conjunction(Part::SysInit);
  CompiledFormula sys_init_holds(sys_init);
  CoverQuery q;
  q.current = q.next = PartialValuation(static_cast<std::size_t>(spec.num_vars()), Truth::Unknown);
  if (semantics == InitSemantics::Standard) {
    // Every input env_init allows needs an initial state with that input satisfying sys_init.
    TernaryFormula f(env_init);
    q.formula = &f;
    for (int k : spec.inputs()) q.free.push_back({k, false});
    for (int s : m.roots)
      if (sys_init_holds(m.at(s), m.at(s))) q.candidates.push_back(&m.at(s));
    if (auto x = find_uncovered(q))
      return "no initial state has the input " + assignment_text(spec, q.free, *x) +
             " (which [ENV_INIT] allows) and satisfies [SYS_INIT]";
  } else {
    // Every valuation env_init & sys_init allow must be an initial state.
    TernaryFormula f(f_and(env_init, sys_init));
    q.formula = &f;
    for (int k = 0; k < spec.num_vars(); ++k) q.free.push_back({k, false});
    for (int s : m.roots) q.candidates.push_back(&m.at(s));
    if (auto x = find_uncovered(q))
      return "the valuation " + assignment_text(spec, q.free, *x) +
             " satisfies [ENV_INIT] and [SYS_INIT] but is no initial state (robotics semantics)";
  }
  return std::nullopt;
}

// f on every edge out of v, in successor order. With many successors it pays to fold v's values
// into f first (transition formulas shrink a lot once the present state is known).
std::vector<char> on_edges(const Model& m, int v, const Formula& f, const CompiledFormula& whole) {
  const std::vector<int>& next = m.successors(v);
  std::vector<char> r(next.size());
  if (next.size() > 16) {
    const CompiledFormula residual(fix_current(f, m.at(v)));
    for (std::size_t k = 0; k < next.size(); ++k) r[k] = residual(m.at(v), m.at(next[k])) ? 1 : 0;
  } else {
    for (std::size_t k = 0; k < next.size(); ++k) r[k] = whole(m.at(v), m.at(next[k])) ? 1 : 0;
  }
  return r;
}

// The states reachable from the roots along edges that keep the environment's safety, and for each
// of them which of its edges do (env_allows[v][k]: the edge to its k-th successor).
struct Reachable {
  std::vector<char> live;
  std::vector<std::vector<char>> env_allows;
};

Reachable reachable(const Model& m) {
  const Formula env_safe = m.spec.conjunction(Part::EnvTrans);
  const CompiledFormula whole(env_safe);
  Reachable r{std::vector<char>(static_cast<std::size_t>(m.size()), 0), std::vector<std::vector<char>>(static_cast<std::size_t>(m.size()))};
  std::vector<int> todo;
  for (int s : m.roots)
    if (!r.live[static_cast<std::size_t>(s)]) r.live[static_cast<std::size_t>(s)] = 1, todo.push_back(s);
  while (!todo.empty()) {
    const int v = todo.back();
    todo.pop_back();
    std::vector<char>& allows = r.env_allows[static_cast<std::size_t>(v)];
    allows = on_edges(m, v, env_safe, whole);
    for (std::size_t k = 0; k < allows.size(); ++k) {
      const auto w = static_cast<std::size_t>(m.successors(v)[k]);
      if (allows[k] && !r.live[w]) r.live[w] = 1, todo.push_back(static_cast<int>(w));
    }
  }
  return r;
}

std::optional<std::string> check_safety(const Model& m, const Reachable& r) {
  const Formula sys_safe = m.spec.conjunction(Part::SysTrans);
  const CompiledFormula whole(sys_safe);
  for (int v = 0; v < m.size(); ++v) {
    if (!r.live[static_cast<std::size_t>(v)]) continue;
    const std::vector<char> keeps = on_edges(m, v, sys_safe, whole);
    for (std::size_t k = 0; k < keeps.size(); ++k) {
      if (!r.env_allows[static_cast<std::size_t>(v)][k] || keeps[k]) continue;
      const int w = m.successors(v)[k];
      const Requirement* q = first_false(m.spec, Part::SysTrans, m.at(v), m.at(w));
      return "the edge from " + m.state(v) + " to " + m.state(w) + " keeps [ENV_TRANS] but violates " +
             (q ? requirement(m.spec, Part::SysTrans, *q) : std::string("[SYS_TRANS]"));
    }
  }
  return std::nullopt;
}

std::optional<std::string> check_successors(const Model& m, const std::vector<char>& live) {
  const Formula env_safe = m.spec.conjunction(Part::EnvTrans);
  for (int v = 0; v < m.size(); ++v) {
    if (!live[static_cast<std::size_t>(v)]) continue;
    const TernaryFormula allowed(fix_current(env_safe, m.at(v)));
    CoverQuery q;
    q.formula = &allowed;
    q.current = known(m.at(v));
    q.next = PartialValuation(static_cast<std::size_t>(m.spec.num_vars()), Truth::Unknown);
    for (int k : m.spec.inputs()) q.free.push_back({k, true});
    for (int w : m.successors(v)) q.candidates.push_back(&m.at(w));
    if (auto x = find_uncovered(q))
      return m.state(v) + " has no successor for the next input " + assignment_text(m.spec, q.free, *x) +
             ", which [ENV_TRANS] allows";
  }
  return std::nullopt;
}

std::optional<std::string> check_livenesses(const Model& m, const Reachable& r) {
  const Gr1Spec& spec = m.spec;
  std::vector<CompiledFormula> assumptions;
  for (const Formula& f : spec.livenesses(Part::EnvLiveness)) assumptions.emplace_back(f);
  const std::vector<Formula> goals = spec.livenesses(Part::SysLiveness);
  for (std::size_t j = 0; j < goals.size(); ++j) {
    CompiledFormula goal(goals[j]);
    std::vector<GraphEdge> edges;
    std::vector<std::vector<char>> fair(assumptions.size());
    for (int v = 0; v < m.size(); ++v) {
      if (!r.live[static_cast<std::size_t>(v)]) continue;
      for (std::size_t k = 0; k < m.successors(v).size(); ++k) {
        const int w = m.successors(v)[k];
        if (!r.env_allows[static_cast<std::size_t>(v)][k] || goal(m.at(v), m.at(w))) continue;
        edges.push_back({v, w});
        for (std::size_t i = 0; i < assumptions.size(); ++i) fair[i].push_back(assumptions[i](m.at(v), m.at(w)) ? 1 : 0);
      }
    }
    std::optional<std::vector<int>> cycle = find_fair_cycle(m.size(), edges, fair);
    if (!cycle) continue;
    std::string walk;
    for (std::size_t k = 0; k < cycle->size(); ++k) {
      if (k) walk += " -> ";
      walk += std::to_string((*cycle)[k]);
    }
    std::string goal_text = spec[Part::SysLiveness].empty()
                                ? std::string("the system liveness `true`")
                                : requirement(spec, Part::SysLiveness, spec[Part::SysLiveness][j]);
    return "the cycle " + walk + " (starting at " + m.state(cycle->front()) +
           ") satisfies every environment liveness but never " + goal_text +
           ": the environment can keep the play there for ever";
  }
  return std::nullopt;
}

}  // namespace

VerifyResult verify_controller(const Gr1Spec& spec, const Controller& controller, InitSemantics semantics) {
  const Model m = project(spec, controller);
  std::optional<std::string> violation = check_initial_states(m, semantics);
  if (!violation) {
    const Reachable r = reachable(m);
    violation = check_safety(m, r);
    if (!violation) violation = check_successors(m, r.live);
    if (!violation) violation = check_livenesses(m, r);
  }
  if (!violation) return {};
  return {false, *violation};
}

}  // namespace mnemo
