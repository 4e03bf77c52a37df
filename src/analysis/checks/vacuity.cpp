#include "analysis/checks/vacuity.hpp"

#include "analysis/checks/game_support.hpp"
#include "analysis/checks/memory_never_set.hpp"
#include "analysis/game_checks.hpp"
#include "synth/gr1_fixpoint.hpp"

namespace mnemo::analysis {

namespace {

// What a sentence's removal must leave unchanged for it to be implied by the others.
struct Solution {
  bool realizable = false;
  bdd winning, initial, moves;
};

Solution solve(SentenceGame& sg) {
  const SymbolicGame& g = sg.game();
  Solution s;
  s.winning = winning_region(g, FixpointOptions{}).z;
  s.realizable = system_initially_wins(g, s.winning, sg.problem().semantics);
  s.initial = g.env_init & g.sys_init & s.winning;
  s.moves = s.winning & g.env_trans & g.sys_trans & g.prime(s.winning);
  return s;
}

bool same(const Solution& a, const Solution& b) {
  return a.realizable == b.realizable && a.winning == b.winning && a.initial == b.initial && a.moves == b.moves;
}

// The conditions of sentence s: guards of its requirements and the settings of memories it made,
// each with whether it is read on the initial states only. Vacuous when none of them ever holds.
struct Condition {
  Formula formula;
  bool initial = false;
};

std::vector<Condition> conditions_of(const Problem& p, int s) {
  std::vector<bool> memory_var(p.spec.variables.size(), false);
  for (const auto& m : p.memories)
    if (m.var >= 0) memory_var[static_cast<std::size_t>(m.var)] = true;
  std::vector<Condition> guards, settings;
  for (Part part : kAllParts) {
    const bool initial = part == Part::EnvInit || part == Part::SysInit;
    for (const Requirement& r : p.spec[part]) {
      if (r.origin != s) continue;
      for (const Formula& c : top_level_conjuncts(r.formula)) {
        if (c->op == Op::Implies) guards.push_back({c->lhs, initial});
        // A memory's update X m <-> ((set | m) & !reset): its setting is `set`.
        if (part == Part::SysTrans && c->op == Op::Iff && c->lhs->op == Op::Atom && c->lhs->primed &&
            memory_var[static_cast<std::size_t>(c->lhs->var)]) {
          Formula kept = c->rhs->op == Op::And ? c->rhs->lhs : c->rhs;
          if (kept->op == Op::Or) settings.push_back({kept->lhs, false});
        }
      }
    }
  }
  // A sentence that made a memory asks something once the memory is set: its other guards read
  // the memory (and its stay, the setting), which without the sentence nothing defines.
  return settings.empty() ? guards : settings;
}

bool never_triggered(SentenceGame& sg, const std::vector<Condition>& conditions) {
  if (conditions.empty()) return false;
  const SymbolicGame& g = sg.game();
  const bdd live = live_states(g);
  const bdd init = g.env_init & g.sys_init & live;
  const bdd reach = reachable_within(g, init, live);
  const bdd steps = reach & g.env_trans & g.sys_trans & g.prime(live);
  SymbolicGame::EncodeMemo memo;
  for (const Condition& c : conditions) {
    const bdd holds = SymbolicGame::encode(c.formula, memo);
    if (((c.initial ? init : steps) & holds) != bddfalse) return false;
  }
  return true;
}

// Whether every run the other sentences and the assumptions allow (from an initial state, keeping
// both safeties, meeting every environment liveness and every other goal infinitely often) meets
// each of sentence s's goals infinitely often too: then none of them asks anything of its own.
bool goals_implied(SentenceGame& sg, int s) {
  const SymbolicGame& g = sg.game();
  const Problem& p = sg.problem();
  const bdd reach = reachable_states(g);
  const bdd steps = reach & g.env_trans & g.sys_trans & g.prime(reach);
  std::vector<bdd> fairness = g.env_liveness;
  fairness.insert(fairness.end(), g.sys_liveness.begin(), g.sys_liveness.end());
  const auto& goals = p.spec[Part::SysLiveness];
  for (std::size_t q = 0; q < goals.size(); ++q) {
    if (goals[q].origin != s) continue;
    if ((reach & fair_states(g, steps & !sg.requirement(Part::SysLiveness, q), fairness)) != bddfalse) return false;
  }
  return true;
}

}  // namespace

Vacuity vacuity(SentenceGame& sg) {
  const Problem& p = sg.problem();
  Vacuity v;
  const std::size_t n = p.sentences.size();
  v.implied.assign(n, false);
  v.never_triggered.assign(n, false);
  const std::vector<bool> system = sentences_of(p, Side::System);
  const std::vector<bool> environment = sentences_of(p, Side::Environment);
  std::vector<bool> keep(n, true);
  for (std::size_t s = 0; s < n; ++s) {
    keep[s] = false;
    sg.select(keep);
    v.never_triggered[s] = never_triggered(sg, conditions_of(p, static_cast<int>(s)));
    keep[s] = true;
  }
  sg.select_all();
  const Solution whole = solve(sg);
  if (!whole.realizable) return v;
  for (std::size_t s = 0; s < n; ++s) {
    if (!system[s] || environment[s] || v.never_triggered[s]) continue;
    keep[s] = false;
    sg.select(keep);
    v.implied[s] = same(whole, solve(sg)) && goals_implied(sg, static_cast<int>(s));
    keep[s] = true;
  }
  sg.select_all();
  return v;
}

std::vector<Finding> check_vacuity(const Problem& p) {
  Vacuity v;
  {
    SentenceGame sg(p);
    v = vacuity(sg);
  }
  // One cause, one finding: memory-never-set tells it for the sentences whose memory is never set.
  std::vector<bool> told(p.sentences.size(), false);
  for (int var : memories_never_set(p))
    for (const auto& m : p.memories)
      if (m.var == var && m.sentence >= 0 && m.sentence < p.num_sentences()) told[static_cast<std::size_t>(m.sentence)] = true;
  std::vector<Finding> out;
  for (int s = 0; s < p.num_sentences(); ++s) {
    const auto k = static_cast<std::size_t>(s);
    if (told[k]) continue;
    if (v.never_triggered[k])
      out.push_back(warning_at(kVacuousRequirement, p, s,
                               "the condition of this sentence can never hold in a run the assumptions and the "
                               "other sentences allow, so it never asks anything",
                               {"a requirement guarded by a condition that never happens is vacuously true: "
                                "the robot is never made to do what it says",
                                "check the condition against the assumptions and the other sentences (a "
                                "sensor assumed never to turn on, a region the robot is kept out of, ...)"},
                               {s}));
    else if (v.implied[k])
      out.push_back(warning_at(kVacuousRequirement, p, s,
                               "this sentence is implied by the others: without it the task is as realizable, "
                               "with the same winning states and the same moves for the robot",
                               {"removing it changes nothing a controller may or must do, so it adds nothing "
                                "(or it says less than you meant)",
                                "remove it, or strengthen it to say what you meant"},
                               {s}));
  }
  return out;
}

}  // namespace mnemo::analysis
