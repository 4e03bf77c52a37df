#include "analysis/checks/game_support.hpp"

#include "analysis/game_checks.hpp"
#include "formula/formula.hpp"

namespace mnemo::analysis {

namespace {

bdd post(const SymbolicGame& g, const bdd& states) {
  const bdd step = bdd_appex(states & g.env_trans, g.sys_trans, bddop_and, g.inputs & g.outputs);
  return g.unprime(step);
}

}  // namespace

bdd reachable_within(const SymbolicGame& game, const bdd& init, const bdd& within) {
  bdd r = init & within;
  for (;;) {
    bdd next = r | (post(game, r) & within);
    if (next == r) return r;
    r = next;
  }
}

bdd reachable_states(const SymbolicGame& game) {
  return reachable_within(game, game.env_init & game.sys_init, bddtrue);
}

bdd live_states(const SymbolicGame& game) {
  bdd x = bddtrue;
  for (;;) {
    bdd next = bdd_appex(game.env_trans & game.sys_trans, game.prime(x), bddop_and, game.next_inputs & game.next_outputs);
    if (next == x) return x;
    x = next;
  }
}

bdd fair_states(const SymbolicGame& game, const bdd& edges, const std::vector<bdd>& fairness) {
  const bdd next = game.next_inputs & game.next_outputs;
  return generalized_buchi(game, fairness, [&](const bdd& t) { return bdd_appex(edges, t, bddop_and, next); });
}

std::vector<bool> sentences_of(const Problem& problem, Side side) {
  std::vector<bool> out(problem.sentences.size(), false);
  const bool env = side == Side::Environment;
  for (Part part : kAllParts) {
    const bool env_part = part == Part::EnvInit || part == Part::EnvTrans || part == Part::EnvLiveness;
    if (env_part != env) continue;
    for (const Requirement& r : problem.spec[part])
      if (r.origin >= 0 && r.origin < problem.num_sentences()) out[static_cast<std::size_t>(r.origin)] = true;
  }
  return out;
}

std::vector<StayRequirement> stay_requirements(const Problem& problem) {
  std::vector<StayRequirement> out;
  if (problem.memories.empty() || problem.region_bits.empty()) return out;
  std::vector<bool> is_bit(problem.spec.variables.size(), false);
  for (int b : problem.region_bits) is_bit[static_cast<std::size_t>(b)] = true;
  const auto& trans = problem.spec[Part::SysTrans];
  for (std::size_t q = 0; q < trans.size(); ++q) {
    const Formula& f = trans[q].formula;
    if (f->op != Op::Implies || trans[q].origin < 0) continue;
    const Formula first = top_level_conjuncts(f->lhs).front();
    if (first->op != Op::Not || first->lhs->op != Op::Atom || first->lhs->primed) continue;
    int memory = -1;
    for (std::size_t m = 0; m < problem.memories.size(); ++m)
      if (problem.memories[m].var == first->lhs->var) memory = static_cast<int>(m);
    if (memory < 0) continue;
    bool only_bits = true, primed = false;
    for_each_atom(f->rhs, [&](int var, bool p) {
      only_bits = only_bits && is_bit[static_cast<std::size_t>(var)];
      primed = primed || p;
    });
    if (only_bits && primed) out.push_back({q, memory, trans[q].origin});
  }
  return out;
}

std::string cite(const Problem& problem, int s) {
  const UserSentence& u = problem.sentences[static_cast<std::size_t>(s)];
  std::string out = u.where.file;
  if (u.where.line > 0) {
    out += ':';
    out += std::to_string(u.where.line);
  }
  out += ": ";
  out += u.text;
  return out;
}

Finding warning_at(const char* check, const Problem& problem, int at, std::string message,
                   std::vector<std::string> notes, std::vector<int> sentences) {
  Finding f;
  f.check = check;
  f.diagnostic.severity = Severity::Warning;
  if (at >= 0 && at < problem.num_sentences()) f.diagnostic.where = problem.sentences[static_cast<std::size_t>(at)].where;
  f.diagnostic.message = std::move(message);
  f.diagnostic.notes = std::move(notes);
  f.sentences = std::move(sentences);
  return f;
}

}  // namespace mnemo::analysis
