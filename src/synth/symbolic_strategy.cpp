#include "synth/symbolic_strategy.hpp"

#include <algorithm>
#include <stdexcept>

#include "synth/symbolic_export.hpp"

namespace mnemo {

namespace {

bdd literal(int var, bool value) { return value ? bdd_ithvar(var) : bdd_nithvar(var); }

bdd conjoin_restricted(const std::vector<bdd>& parts, const bdd& at) {
  bdd r = bddtrue;
  for (const bdd& p : parts) r &= bdd_restrict(p, at);
  return r;
}

}  // namespace

SymbolicStrategy::SymbolicStrategy(const SymbolicController& c)
    // Room for the table, its primed copies and a run's own nodes from the start (measured on
    // amba_04: the table growing during the first move cost it 13 ms).
    : manager_(std::make_unique<BddManager>(static_cast<int>(c.variables.size()), c.order,
                                            static_cast<int>(std::min<std::size_t>(c.nodes.size() * 4 + 20'000, 50'000'000)))),
      variables_(c.variables),
      num_inputs_(c.num_inputs),
      robotics_(c.robotics) {
  const int n = static_cast<int>(variables_.size());
  to_next_ = bdd_newpair();
  next_inputs_ = bddtrue;
  next_outputs_ = bddtrue;
  bdd current_outputs = bddtrue;
  std::vector<int> current_output_vars;
  for (int k = 0; k < n; ++k) {
    bdd_setpair(to_next_, BddManager::unprimed(k), BddManager::primed(k));
    current_vars_.push_back(BddManager::unprimed(k));
    if (static_cast<std::size_t>(k) < num_inputs_) {
      next_input_vars_.push_back(BddManager::primed(k));
      next_inputs_ &= bdd_ithvar(BddManager::primed(k));
    } else {
      next_output_vars_.push_back(BddManager::primed(k));
      next_outputs_ &= bdd_ithvar(BddManager::primed(k));
      current_output_vars.push_back(BddManager::unprimed(k));
      current_outputs &= bdd_ithvar(BddManager::unprimed(k));
    }
  }
  std::vector<bdd> built = import_nodes(c);
  // No automatic reordering from here on: the file has the order sifting found during synthesis,
  // and a run makes few nodes, so a sift set off by a collection would cost a step ten of
  // milliseconds (measured on amba_04) for nothing.
  bdd_disable_reorder();
  auto all = [&](const std::vector<std::uint32_t>& ids) {
    std::vector<bdd> out;
    for (std::uint32_t id : ids) out.push_back(built.at(id));
    return out;
  };
  z_ = built.at(c.z);
  next_z_ = bdd_replace(z_, to_next_);
  env_trans_ = all(c.env_trans);
  sys_trans_ = all(c.sys_trans);
  sys_liveness_ = all(c.sys_liveness);
  for (const bdd& a : all(c.env_liveness)) not_env_liveness_.push_back(!a);
  for (const SymbolicGoal& g : c.goals) {
    GoalStrategy goal;
    goal.y = all(g.y);
    goal.forced.assign(g.forced.begin(), g.forced.end());
    goal.moves_down = all(g.moves_down);
    goal.goal_moves = all(g.goal_moves);
    std::vector<bdd> ys;
    for (const bdd& y : goal.y) ys.push_back(bdd_replace(y, to_next_));
    if (!goal.moves_down.empty()) ys = goal.moves_down;  // by cost: over (v, v')
    next_y_.push_back(std::move(ys));
    std::vector<std::vector<bdd>> xs;
    for (const auto& layer : g.x) {
      goal.x.push_back(all(layer));
      std::vector<bdd> primed;
      for (const bdd& x : goal.x.back()) primed.push_back(bdd_replace(x, to_next_));
      xs.push_back(std::move(primed));
    }
    next_x_.push_back(std::move(xs));
    goals_.push_back(std::move(goal));
  }
  for (const SymbolicAssumption& a : c.assumptions)
    assumptions_.push_back({BrokenAssumption{a.text, SourceLocation{a.file, a.line, a.column, 1, a.text}}, built.at(a.root)});
  const bdd env_init = built.at(c.env_init), sys_init = built.at(c.sys_init);
  // Extraction's initial states (strategy_extraction.cpp): robotics, every state of both; standard,
  // per initial input the least outputs of sys_init & Z.
  initial_ = robotics_ ? env_init & sys_init : env_init & least_outputs(sys_init & z_, current_output_vars, current_outputs);
}

SymbolicStrategy::~SymbolicStrategy() {
  // Every bdd goes before the manager (declared first, destroyed last); the pair is BuDDy's.
  if (to_next_ != nullptr) bdd_freepair(to_next_);
}

const std::vector<bool>& SymbolicStrategy::valuation(int state) const {
  return states_.at(static_cast<std::size_t>(state)).valuation;
}

std::string SymbolicStrategy::rank(int state) const { return std::to_string(goal(state)); }

bool SymbolicStrategy::holds(const bdd& f, const std::vector<bool>& current) const {
  BDD node = f.id();
  while (node > 1) {
    const int var = bdd_var(node);
    // The sets walked here read the current state only; a primed variable would be free.
    const bool value = var % 2 == 0 && current[static_cast<std::size_t>(var / 2)];
    node = value ? bdd_high(node) : bdd_low(node);
  }
  return node == 1;
}

bdd SymbolicStrategy::current_cube(const std::vector<bool>& v) const {
  bdd c = bddtrue;
  for (std::size_t k = 0; k < v.size(); ++k) c &= literal(current_vars_[k], v[k]);
  return c;
}

bdd SymbolicStrategy::next_inputs_cube(const std::vector<bool>& inputs) const {
  if (inputs.size() < num_inputs_) throw std::invalid_argument("symbolic strategy: fewer inputs than the controller has");
  bdd c = bddtrue;
  for (std::size_t k = 0; k < num_inputs_; ++k) c &= literal(next_input_vars_[k], inputs[k]);
  return c;
}

int SymbolicStrategy::state_of(std::vector<bool> v, std::size_t goal) {
  auto [it, fresh] = index_.emplace(std::make_pair(v, goal), static_cast<int>(states_.size()));
  if (fresh) {
    State s;
    s.valuation = std::move(v);
    s.goal = goal;
    states_.push_back(std::move(s));
  }
  return it->second;
}

SymbolicStrategy::State& SymbolicStrategy::expanded(int state) {
  State& s = states_.at(static_cast<std::size_t>(state));
  if (s.expanded) return s;
  s.cell = locate_cell(goals_[s.goal], [&](const bdd& set) { return holds(set, s.valuation); });
  const bdd here = current_cube(s.valuation);
  const GoalStrategy& g = goals_[s.goal];
  const bool by_cost = !g.moves_down.empty();
  s.local = {conjoin_restricted(sys_trans_, here), bdd_restrict(sys_liveness_[s.goal], here),
             bdd_restrict(not_env_liveness_[s.cell.i], here), conjoin_restricted(env_trans_, here)};
  if (by_cost) s.local.goal_here &= bdd_restrict(g.goal_moves[s.cell.r], here);
  s.lower = by_cost ? bdd_restrict(next_y_[s.goal][s.cell.r], here) : next_y_[s.goal][s.cell.r];
  s.expanded = true;
  return s;
}

bool SymbolicStrategy::forced_progress(const std::vector<bool>& valuation, std::size_t goal) const {
  const GoalStrategy& g = goals_.at(goal);
  if (g.forced.empty() || !holds(g.y.back(), valuation)) return false;
  return g.forced[locate_cell(g, [&](const bdd& set) { return holds(set, valuation); }).r] != 0;
}

std::optional<int> SymbolicStrategy::start(const std::vector<std::pair<int, bool>>& fixed,
                                           const std::vector<int>& prefer_false) {
  bdd matching = initial_;
  for (const auto& [column, value] : fixed) matching &= literal(current_vars_.at(static_cast<std::size_t>(column)), value);
  if (matching == bddfalse) return std::nullopt;
  bdd preferred = matching;
  for (int column : prefer_false) preferred &= bdd_nithvar(current_vars_.at(static_cast<std::size_t>(column)));
  bdd f = preferred != bddfalse ? preferred : matching;
  // The least valuation, lexicographically in declared order.
  std::vector<bool> v(current_vars_.size(), false);
  for (std::size_t k = 0; k < v.size(); ++k) {
    const bdd low = bdd_restrict(f, bdd_nithvar(current_vars_[k]));
    if (low == bddfalse) {
      v[k] = true;
      f = bdd_restrict(f, bdd_ithvar(current_vars_[k]));
    } else {
      f = low;
    }
  }
  return state_of(std::move(v), 0);
}

std::vector<int> SymbolicStrategy::moves(int state, const std::vector<bool>& inputs) {
  const bdd x = next_inputs_cube(inputs);
  State& s = expanded(state);
  const LocalOptions local{bdd_restrict(s.local.moves, x), bdd_restrict(s.local.goal_here, x),
                           bdd_restrict(s.local.unfair_here, x), bdd_restrict(s.local.env_here, x)};
  if (local.env_here == bddfalse) return {};
  const std::size_t j = s.goal;
  const bdd next_z = bdd_restrict(next_z_, x);
  const bdd next_lower = bdd_restrict(s.lower, x);
  const bdd next_same = bdd_restrict(next_x_[j][s.cell.r][s.cell.i], x);
  const CanonicalChoice choice =
      canonical_choice(local, {next_z, next_lower, next_same}, next_outputs_, next_output_vars_);
  if (choice.choice == bddfalse) throw std::logic_error("symbolic strategy: an admissible input has no move");
  // One input: the choice is a single cube over the primed outputs.
  std::vector<bool> next(inputs.begin(), inputs.begin() + static_cast<std::ptrdiff_t>(num_inputs_));
  next.resize(variables_.size(), false);
  for (BDD node = choice.choice.id(); node > 1;) {
    const int var = bdd_var(node);
    const bool high = bdd_low(node) == 0;
    next[static_cast<std::size_t>(var / 2)] = high;
    node = high ? bdd_high(node) : bdd_low(node);
  }
  const std::size_t goal = choice.goal_possible != bddfalse ? (j + 1) % goals_.size() : j;
  if (choice.waits != bddfalse && waiting_layer(goals_[j], s.cell.r)) s.waits_for = static_cast<int>(s.cell.i);
  return {state_of(std::move(next), goal)};
}

std::optional<std::vector<bool>> SymbolicStrategy::random_inputs(int state, std::mt19937_64& rng) {
  bdd f = expanded(state).local.env_here;  // over the primed inputs
  if (f == bddfalse) return std::nullopt;
  std::vector<bool> inputs(num_inputs_, false);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  // Bit by bit, each value with the share of admissible inputs it leaves: uniform over them all.
  for (std::size_t k = 0; k < num_inputs_; ++k) {
    // Both counts over all the primed inputs: the ones already drawn double both alike, so the
    // share is exact (and the same as an explicit table's, ExplicitStrategy::random_inputs).
    const bdd low = f & bdd_nithvar(next_input_vars_[k]);
    const double total = bdd_satcountset(f, next_inputs_);
    const double zeros = bdd_satcountset(low, next_inputs_);
    inputs[k] = unit(rng) * total >= zeros;
    f = inputs[k] ? f & bdd_ithvar(next_input_vars_[k]) : low;
  }
  return inputs;
}

std::vector<BrokenAssumption> SymbolicStrategy::broken_assumptions(int state, const std::vector<bool>& inputs) const {
  const State& s = states_.at(static_cast<std::size_t>(state));
  std::vector<BrokenAssumption> broken;
  for (const auto& [assumption, f] : assumptions_) {
    BDD node = f.id();
    while (node > 1) {
      const int var = bdd_var(node);
      const auto k = static_cast<std::size_t>(var / 2);
      // env_trans reads no primed outputs (gr1/spec.hpp); such a variable would be free.
      const bool value = var % 2 == 0 ? s.valuation[k] : (k < num_inputs_ && k < inputs.size() && inputs[k]);
      node = value ? bdd_high(node) : bdd_low(node);
    }
    if (node == 0) broken.push_back(assumption);
  }
  return broken;
}

}  // namespace mnemo
