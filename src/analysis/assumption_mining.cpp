#include "analysis/assumption_mining.hpp"

#include <algorithm>
#include <chrono>
#include <optional>
#include <set>
#include <tuple>

#include "analysis/checks/game_support.hpp"
#include "analysis/game_checks.hpp"
#include "synth/gr1_fixpoint.hpp"

namespace mnemo::analysis {

namespace {

using Clock = std::chrono::steady_clock;

bdd current(int var, bool value) { return value ? bdd_ithvar(2 * var) : bdd_nithvar(2 * var); }
bdd next(int var, bool value) { return value ? bdd_ithvar(2 * var + 1) : bdd_nithvar(2 * var + 1); }

bdd clause_bdd(const Problem& p, const Clause& c) {
  if (c.kind == Clause::Kind::Proposition) return current(c.index, c.positive);
  bdd any = bddfalse;
  std::vector<bool> v(static_cast<std::size_t>(p.spec.num_vars()), false);
  for (int code : p.region_names[static_cast<std::size_t>(c.index)].codes) {
    p.set_region(v, static_cast<std::size_t>(code));
    bdd cube = bddtrue;
    for (int b : p.region_bits) cube &= current(b, v[static_cast<std::size_t>(b)]);
    any |= cube;
  }
  return c.positive ? any : !any;
}

// The conditions a safety may be narrowed by: the user's regions (the map's own, not locatives or
// `others`), every sensor and, for a task, its actions (for .slugsin, every output).
std::vector<Clause> vocabulary(const Problem& p) {
  std::vector<Clause> out;
  for (std::size_t r = 0; r < p.region_names.size(); ++r)
    if (!p.region_names[r].locative && p.region_names[r].name != "others")
      out.push_back({Clause::Kind::Region, static_cast<int>(r), true});
  std::set<int> actions;
  for (const auto& d : p.declarations)
    if (d.kind == "action") actions.insert(d.var);
  for (int k = 0; k < p.spec.num_vars(); ++k) {
    const bool input = p.spec.variables[static_cast<std::size_t>(k)].owner == Owner::Env;
    if (!input && !(p.regions.empty() ? true : actions.count(k) > 0)) continue;
    out.push_back({Clause::Kind::Proposition, k, true});
    out.push_back({Clause::Kind::Proposition, k, false});
  }
  return out;
}

// Every move (state, next input) the counterstrategy makes from a reachable state, or bddtrue when
// it cannot say (truncated, or no automaton).
bdd counterstrategy_moves(const Problem& p, const Counterstrategy* cs) {
  if (!cs || cs->truncated) return bddtrue;
  const auto& states = cs->automaton.states;
  const auto inputs = p.spec.inputs();
  auto state_cube = [&](const std::vector<bool>& v) {
    bdd c = bddtrue;
    for (int k = 0; k < p.spec.num_vars(); ++k) c &= current(k, v[static_cast<std::size_t>(k)]);
    return c;
  };
  auto input_cube = [&](const std::vector<bool>& v) {
    bdd c = bddtrue;
    for (int k : inputs) c &= next(k, v[static_cast<std::size_t>(k)]);
    return c;
  };
  bdd moves = bddfalse;
  for (const auto& s : states) {
    const bdd here = state_cube(s.valuation);
    for (int t : s.successors) moves |= here & input_cube(states[static_cast<std::size_t>(t)].valuation);
  }
  for (const auto& [state, move] : cs->dead_end_moves)
    moves |= state_cube(states[static_cast<std::size_t>(state)].valuation) & input_cube(move);
  return moves;
}

class Miner {
 public:
  Miner(SentenceGame& sg, const Counterstrategy* cs, const MiningOptions& o)
      : p_(sg.problem()), g_(sg.game()), options_(o), start_(Clock::now()) {
    base_trans_ = g_.env_trans;
    base_live_ = g_.env_liveness;
    moves_ = counterstrategy_moves(p_, cs);
    bdd vars = bddtrue;
    for (int k = 0; k < p_.spec.num_vars(); ++k) vars &= bdd_ithvar(2 * k);
    for (int k : p_.spec.inputs()) vars &= bdd_ithvar(2 * k + 1);
    move_vars_ = vars;
    all_moves_ = bdd_satcountset(base_trans_, move_vars_);
    vocabulary_ = vocabulary(p_);
  }
  ~Miner() { restore(); }

  MiningResult run() {
    MiningResult result;
    std::vector<MinedAssumption> fixed;  // the greedy rounds' choices
    for (int round = 0; round < options_.max_assumptions && !out_of_time(); ++round) {
      std::vector<MinedRepair> found = singles(fixed);
      if (!found.empty()) {
        result.repairs = std::move(found);
        break;
      }
      if (round + 1 == options_.max_assumptions) break;
      const auto best = most_growing(fixed);
      if (!best) break;
      fixed.push_back(*best);
    }
    result.games = games_;
    result.timed_out = out_of_time();
    return result;
  }

 private:
  bool out_of_time() const { return std::chrono::duration<double>(Clock::now() - start_).count() > options_.seconds; }

  void restore() {
    g_.env_trans = base_trans_;
    g_.env_liveness = base_live_;
  }
  void impose(const std::vector<MinedAssumption>& set) {
    restore();
    for (const auto& a : set) {
      if (a.liveness) g_.env_liveness.push_back(assumption_bdd(p_, a));
      else g_.env_trans &= assumption_bdd(p_, a);
    }
  }
  bool realizable_with(const std::vector<MinedAssumption>& set) {
    impose(set);
    ++games_;
    const bool ok = realizable(g_, p_.semantics);
    restore();
    return ok;
  }
  // Well separated with the set added (the robot cannot force the environment out of its assumptions
  // from an initial or a reachable state), as analysis/checks/well_separation.hpp decides it; not
  // asked where the task already was not (repair.hpp then checks the added sentences are not to blame).
  bool separated_with(const std::vector<MinedAssumption>& set) {
    if (!options_.well_separated) return true;
    impose(set);
    const bdd init = g_.env_init & g_.sys_init;
    const bdd lost = !env_winning(g_);
    const bool ok = init == bddfalse || ((init & lost) == bddfalse && (reachable_states(g_) & lost) == bddfalse);
    restore();
    return ok;
  }
  double forbidden(const std::vector<MinedAssumption>& set) const {
    if (all_moves_ <= 0) return 0;
    bdd allowed = base_trans_;
    for (const auto& a : set)
      if (!a.liveness) allowed &= assumption_bdd(p_, a);
    return 1.0 - bdd_satcountset(allowed, move_vars_) / all_moves_;
  }
  // A safety helps against this counterstrategy only if it forbids one of its moves.
  bool may_help(const MinedAssumption& a) const {
    return a.liveness || (moves_ & !assumption_bdd(p_, a)) != bddfalse;
  }

  std::vector<MinedAssumption> candidates() const {
    std::vector<MinedAssumption> out;
    for (int s : p_.spec.inputs())
      for (bool v : {false, true}) {
        out.push_back({false, s, v, {}});
        for (const Clause& c : vocabulary_) {
          if (c.kind == Clause::Kind::Region && !c.positive) continue;
          out.push_back({false, s, v, {c}});
        }
      }
    for (int s : p_.spec.inputs())
      for (bool v : {false, true}) out.push_back({true, s, v, {}});
    return out;
  }

  // The safety made as weak as it goes: conditions added, one at a time, keeping it a repair.
  // The steps of the narrowing, from `a` itself to its weakest form, each with its conditions sorted.
  std::vector<MinedAssumption> narrowed(MinedAssumption a, const std::vector<MinedAssumption>& fixed) {
    std::vector<MinedAssumption> chain = {a};
    if (a.liveness) return chain;
    auto with = [&](const MinedAssumption& x) {
      std::vector<MinedAssumption> set = fixed;
      set.push_back(x);
      return set;
    };
    while (static_cast<int>(a.when.size()) < options_.max_conditions && !out_of_time()) {
      std::optional<MinedAssumption> best;
      double best_forbidden = forbidden(with(a));
      for (const Clause& c : vocabulary_) {
        const bool used = std::any_of(a.when.begin(), a.when.end(), [&](const Clause& w) {
          return w.kind == c.kind && (w.index == c.index || c.kind == Clause::Kind::Region);
        });
        if (used) continue;
        MinedAssumption b = a;
        b.when.push_back(c);
        if ((clause_and(b.when)) == bddfalse) continue;
        const double f = forbidden(with(b));
        if (f >= best_forbidden || !may_help(b) || !realizable_with(with(b)) || !separated_with(with(b))) continue;
        best = b;
        best_forbidden = f;
        if (out_of_time()) break;
      }
      if (!best) break;
      a = *best;
      chain.push_back(a);
    }
    // One order for the same conditions, whichever was found first: regions, then propositions.
    for (MinedAssumption& step : chain)
      std::sort(step.when.begin(), step.when.end(), [](const Clause& x, const Clause& y) {
        return std::tie(x.kind, x.index, x.positive) < std::tie(y.kind, y.index, y.positive);
      });
    return chain;
  }
  bdd clause_and(const std::vector<Clause>& when) const {
    bdd c = bddtrue;
    for (const Clause& w : when) c &= clause_bdd(p_, w);
    return c;
  }

  std::vector<MinedRepair> singles(const std::vector<MinedAssumption>& fixed) {
    std::vector<MinedRepair> out;
    std::vector<std::vector<MinedRepair>> found;  // groups: a sentence, then its weakest form
    std::size_t groups[2] = {0, 0};  // safeties, livenesses found
    for (const MinedAssumption& a : candidates()) {
      if (out_of_time()) break;
      std::size_t& count = groups[a.liveness ? 1 : 0];
      if (count >= (a.liveness ? options_.max_livenesses : options_.max_repairs) || !may_help(a)) continue;
      std::vector<MinedAssumption> set = fixed;
      set.push_back(a);
      if (!realizable_with(set) || !separated_with(set)) continue;
      // The sentence with one condition (or none, where no condition can be added), then its weakest
      // form right after it.
      const std::vector<MinedAssumption> chain = narrowed(a, fixed);
      std::vector<std::vector<MinedAssumption>> forms;
      for (std::size_t k : {std::min<std::size_t>(1, chain.size() - 1), chain.size() - 1}) {
        set.back() = chain[k];
        if (forms.empty() || forms.back() != set) forms.push_back(set);
      }
      std::vector<MinedRepair> group;
      for (const auto& form : forms) {
        const bool seen = std::any_of(found.begin(), found.end(), [&](const auto& g) {
          return std::any_of(g.begin(), g.end(), [&](const MinedRepair& r) { return r.assumptions == form; });
        });
        if (!seen) group.push_back({form, forbidden(form)});
      }
      if (!group.empty()) {
        found.push_back(std::move(group));
        ++count;
      }
    }
    // Safeties before livenesses, then the weakest first (a sentence and its weakest form together).
    std::stable_sort(found.begin(), found.end(), [](const auto& x, const auto& y) {
      const bool lx = x.front().assumptions.back().liveness, ly = y.front().assumptions.back().liveness;
      if (lx != ly) return !lx;
      return x.back().forbidden < y.back().forbidden;
    });
    for (const auto& g : found) out.insert(out.end(), g.begin(), g.end());
    return out;
  }

  // For the greedy round: the candidate that most grows the system's winning region.
  std::optional<MinedAssumption> most_growing(const std::vector<MinedAssumption>& fixed) {
    bdd all_current = bddtrue;
    for (int k = 0; k < p_.spec.num_vars(); ++k) all_current &= bdd_ithvar(2 * k);
    auto won = [&](const std::vector<MinedAssumption>& set) {
      impose(set);
      ++games_;
      const double n = bdd_satcountset(winning_region(g_, {}).z, all_current);
      restore();
      return n;
    };
    double best_won = won(fixed);
    std::optional<MinedAssumption> best;
    for (const MinedAssumption& a : candidates()) {
      if (out_of_time()) break;
      if (!may_help(a)) continue;
      std::vector<MinedAssumption> set = fixed;
      set.push_back(a);
      const double n = won(set);
      if (n > best_won) {
        best_won = n;
        best = a;
      }
    }
    return best;
  }

  const Problem& p_;
  SymbolicGame& g_;
  MiningOptions options_;
  Clock::time_point start_;
  bdd base_trans_, moves_, move_vars_;
  std::vector<bdd> base_live_;
  double all_moves_ = 0;
  std::vector<Clause> vocabulary_;
  long games_ = 0;
};

}  // namespace

bdd assumption_bdd(const Problem& problem, const MinedAssumption& a) {
  if (a.liveness) return current(a.sensor, a.value);
  bdd when = bddtrue;
  for (const Clause& c : a.when) when &= clause_bdd(problem, c);
  return (!when) | next(a.sensor, a.value);
}

MiningResult mine_assumptions(SentenceGame& game, const Counterstrategy* counterstrategy, const MiningOptions& options) {
  game.select_all();
  MiningResult result;
  {
    Miner miner(game, counterstrategy, options);
    result = miner.run();
  }
  game.select_all();
  return result;
}

}  // namespace mnemo::analysis
