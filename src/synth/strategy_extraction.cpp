#include "synth/strategy_extraction.hpp"

#include "synth/strategy_step.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>
#include <unordered_map>

namespace mnemo {

namespace {

// A valuation of the specification's propositions, one byte (0 or 1) each, in declaration order:
// inputs come first, so comparing two such strings orders them by inputs first, lexicographically.
using Valuation = std::string;

// Controllers have millions of edges; each successor is found, sorted and looked up as a packed
// key: proposition k at the k-th most significant bit, so that the keys' natural order is the
// lexicographic order of the Valuations. Up to 64 propositions a key is one machine word; beyond,
// a string of bytes (up to 120 propositions still in std::string's inline buffer).
struct WordKeys {
  using Key = std::uint64_t;
  static constexpr std::size_t max_props = 64;
  static Key empty(std::size_t) { return 0; }
  static bool get(const Key& key, std::size_t k) { return (key >> (63 - k)) & 1; }
  static void set(Key& key, std::size_t k, bool value) {
    const Key mask = Key{1} << (63 - k);
    key = value ? key | mask : key & ~mask;
  }
};

struct ByteKeys {
  using Key = std::string;
  static Key empty(std::size_t props) { return Key((props + 7) / 8, 0); }
  static bool get(const Key& key, std::size_t k) {
    return (static_cast<unsigned char>(key[k / 8]) >> (7 - k % 8)) & 1;
  }
  static void set(Key& key, std::size_t k, bool value) {
    const auto mask = static_cast<unsigned char>(0x80 >> (k % 8));
    const auto byte = static_cast<unsigned char>(key[k / 8]);
    key[k / 8] = static_cast<char>(value ? byte | mask : byte & ~mask);
  }
};

// Truth of a BDD at a packed valuation, read in the current state (primed = false) or the next one.
template <class Keys>
bool holds_at(const bdd& f, const typename Keys::Key& v, bool primed) {
  BDD node = f.id();
  while (node > 1) {
    int var = bdd_var(node);
    // A variable of the other state is free: any branch would do, take the low one.
    bool value = (var % 2 == 1) == primed && Keys::get(v, static_cast<std::size_t>(var / 2));
    node = value ? bdd_high(node) : bdd_low(node);
  }
  return node == 1;
}

bdd literal(int var, bool value) { return value ? bdd_ithvar(var) : bdd_nithvar(var); }

// Calls visit(bits) for every assignment of `vars` (BuDDy variables, in this order) satisfying f, in
// lexicographic order with 0 before 1. Variables of f not in `vars` are existentially free.
void for_each_assignment(const bdd& f, const std::vector<int>& vars, const std::function<void(const Valuation&)>& visit) {
  Valuation bits(vars.size(), 0);
  std::function<void(const bdd&, std::size_t)> walk = [&](const bdd& g, std::size_t k) {
    if (g == bddfalse) return;
    if (k == vars.size()) return visit(bits);
    for (char bit = 0; bit < 2; ++bit) {
      bits[k] = bit;
      walk(bdd_restrict(g, literal(vars[k], bit)), k + 1);
    }
  };
  walk(f, 0);
}

// The least assignment of `vars` (in this order, 0 preferred) satisfying f; f must be satisfiable.
Valuation least_assignment(bdd f, const std::vector<int>& vars) {
  Valuation bits(vars.size(), 0);
  for (std::size_t k = 0; k < vars.size(); ++k) {
    bdd low = bdd_restrict(f, bdd_nithvar(vars[k]));
    if (low == bddfalse) {
      bits[k] = 1;
      f = bdd_restrict(f, bdd_ithvar(vars[k]));
    } else {
      f = low;
    }
  }
  return bits;
}

bdd cube_of(const std::vector<int>& vars, const Valuation& bits) {
  bdd c = bddtrue;
  for (std::size_t k = 0; k < vars.size(); ++k) c &= literal(vars[k], bits[k]);
  return c;
}

template <class Keys>
class Extractor {
  using Key = typename Keys::Key;

 public:
  Extractor(const SymbolicGame& game, const WinningRegion& region, std::size_t max_size)
      : game_(game), region_(region), max_size_(max_size) {
    const Gr1Spec& spec = game.spec;
    for (int k : spec.inputs()) inputs_.push_back(BddManager::unprimed(k));
    for (int k : spec.outputs()) {
      outputs_.push_back(BddManager::unprimed(k));
      next_outputs_.push_back(BddManager::primed(k));
    }
    for (int k = 0; k < spec.num_vars(); ++k) all_.push_back(BddManager::unprimed(k));
    next_z_ = game.prime(region.z);
    for (const GoalStrategy& g : region.goals) {
      std::vector<bdd> ys;
      for (const bdd& y : g.y) ys.push_back(game.prime(y));
      if (!g.moves_down.empty()) ys.assign(g.moves_down.begin(), g.moves_down.end());  // by cost: over (v, v')
      next_y_.push_back(std::move(ys));
      std::vector<std::vector<bdd>> xs;
      for (const auto& layer : g.x) {
        std::vector<bdd> primed;
        for (const bdd& x : layer) primed.push_back(game.prime(x));
        xs.push_back(std::move(primed));
      }
      next_x_.push_back(std::move(xs));
    }
    by_goal_.resize(region.goals.size());
    for (const bdd& a : game.env_liveness) not_env_liveness_.push_back(!a);
  }

  Controller run(InitSemantics semantics) {
    add_initial_states(semantics);
    for (std::size_t s = 0; s < valuations_.size(); ++s) expand(s);

    Controller c;
    c.variables = game_.spec.names();
    c.num_inputs = inputs_.size();
    c.initial = std::move(initial_);
    c.states.resize(valuations_.size());
    for (std::size_t s = 0; s < valuations_.size(); ++s) {
      ControllerState& st = c.states[s];
      const Valuation v = unpack(valuations_[s]);
      st.valuation.assign(v.begin(), v.end());
      st.rank = std::to_string(goal_of_[s]);
      st.waits_for = waits_for_[s];
      st.successors = std::move(successors_[s]);
    }
    return c;
  }

 private:
  void add_initial_states(InitSemantics semantics) {
    if (semantics == InitSemantics::Robotics) {
      for_each_assignment(game_.env_init & game_.sys_init, all_,
                          [&](const Valuation& v) { initial_.push_back(state(v, 0)); });
      return;
    }
    const bdd winning_start = game_.sys_init & region_.z;
    for_each_assignment(game_.env_init, inputs_, [&](const Valuation& x) {
      bdd choices = bdd_restrict(winning_start, cube_of(inputs_, x));
      initial_.push_back(state(x + least_assignment(choices, outputs_), 0));
    });
  }

  Key pack(const Valuation& v) const {
    Key key = Keys::empty(v.size());
    for (std::size_t k = 0; k < v.size(); ++k) Keys::set(key, k, v[k]);
    return key;
  }

  Valuation unpack(const Key& key) const {
    Valuation v(all_.size(), 0);
    for (std::size_t k = 0; k < v.size(); ++k) v[k] = Keys::get(key, k);
    return v;
  }

  int state(const Valuation& v, std::size_t goal) { return state_of(pack(v), goal); }

  int state_of(const Key& v, std::size_t goal) {
    auto [it, fresh] = by_goal_[goal].emplace(v, static_cast<int>(valuations_.size()));
    if (fresh) {
      check_size(1, 0);
      valuations_.push_back(v);
      goal_of_.push_back(goal);
      waits_for_.push_back(-1);
      successors_.emplace_back();
    }
    return it->second;
  }

  void expand(std::size_t id) {
    const Key at = valuations_[id];  // a copy: valuations_ grows below
    const Valuation v = unpack(at);
    const std::size_t j = goal_of_[id];
    const StrategyCell cell = locate_cell(region_.goals[j], [&](const bdd& set) { return holds_at<Keys>(set, at, false); });
    const std::size_t r = cell.r, i = cell.i;

    // What the state's options read of it; states that agree on these have the same successors.
    const bdd here = cube_of(all_, v);
    const GoalStrategy& g = region_.goals[j];
    const bool by_cost = !g.moves_down.empty();
    const bdd goal_here = bdd_restrict(game_.sys_liveness[j], here);
    const std::array<bdd, 5> local{game_.sys_trans_at(here), by_cost ? goal_here & bdd_restrict(g.goal_moves[r], here) : goal_here,
                                   bdd_restrict(not_env_liveness_[i], here), game_.env_trans_at(here),
                                   by_cost ? bdd_restrict(next_y_[j][r], here) : next_y_[j][r]};
    const OptionsKey key{j, r, i, local[0].id(), local[1].id(), local[2].id(), local[3].id(), local[4].id()};
    auto known = successors_by_options_.find(key);
    if (known != successors_by_options_.end()) {
      ++classes_reused_;
      check_size(0, known->second.successors.size());
      successors_[id] = known->second.successors;
      waits_for_[id] = known->second.waits_for;
      return;
    }
    // The successors' state numbers are the same for every state with these options (j is in the
    // key): found once, copied after, so that most edges cost no lookup.
    const std::size_t next_goal = (j + 1) % region_.goals.size();
    Successors successors;
    bool waits = false;
    const std::vector<Step> steps = steps_of(local, local[4], next_x_[j][r][i], waits);
    check_size(0, steps.size());
    for (const Step& step : steps) successors.successors.push_back(state_of(step.next, step.reaches_goal ? next_goal : j));
    successors.waits_for = waits && waiting_layer(g, r) ? static_cast<int>(i) : -1;
    waits_for_[id] = successors.waits_for;
    // Where states rarely share their options (every variable matters, as on grids), the pinned
    // BDDs would only fill the node table, and with it cause collections and reorderings.
    if (successors_by_options_.size() < kClassesOnTrial || classes_reused_ >= successors_by_options_.size()) {
      pinned_.insert(pinned_.end(), local.begin(), local.end());
      successors_by_options_.emplace(key, successors);
    }
    successors_[id] = std::move(successors.successors);
  }

  static constexpr std::size_t kClassesOnTrial = 1000;

  void check_size(std::size_t more_states, std::size_t more_transitions) {
    states_ += more_states;
    transitions_ += more_transitions;
    if (states_ + transitions_ > max_size_) throw ControllerTooLarge(max_size_, states_, transitions_);
  }

  struct Step {
    Key next;
    bool reaches_goal;
  };

  // The successors a state's options allow, sorted, from what the options read of the state: rho_s,
  // J^s_j (by cost: the goal moves its distance allows), !J^e_i, rho_e and the b-option's target
  // restricted to it. All next inputs at once: the relation over (x', y') of
  // the first possible option, made a function of x' by taking each output 0 where some completion
  // allows it, in declared order.
  std::vector<Step> steps_of(const std::array<bdd, 5>& local, const bdd& next_lower, const bdd& next_same,
                             bool& waits) const {
    const CanonicalChoice c = canonical_choice({local[0], local[1], local[2], local[3]}, {next_z_, next_lower, next_same},
                                               game_.next_outputs, next_outputs_);
    waits = c.waits != bddfalse;
    const bdd& choice = c.choice;
    const bdd& goal_possible = c.goal_possible;
    std::vector<Key> next = next_states(choice);
    std::sort(next.begin(), next.end());
    std::vector<Step> steps;
    steps.reserve(next.size());
    for (const Key& n : next) steps.push_back({n, holds_at<Keys>(goal_possible, n, true)});
    return steps;
  }

  // The next-state valuations of `f` (over next-state variables, y' a function of x'), x'
  // variables absent from a path taking both values. Walks the diagram: no BDD operations.
  std::vector<Key> next_states(const bdd& f) const {
    std::vector<Key> found;
    Key v = Keys::empty(all_.size());
    std::vector<char> fixed(all_.size(), 0);
    auto set = [&](std::size_t k, bool value) { Keys::set(v, k, value); };
    std::function<void(std::size_t)> expand_inputs = [&](std::size_t k) {
      while (k < inputs_.size() && fixed[k]) ++k;
      if (k == inputs_.size()) {
        // One state's successors alone can be beyond the bound (2^inputs of them).
        if (states_ + transitions_ + found.size() >= max_size_)
          throw ControllerTooLarge(max_size_, states_, transitions_ + found.size() + 1);
        return found.push_back(v);
      }
      set(k, false);
      expand_inputs(k + 1);
      set(k, true);
      expand_inputs(k + 1);
      set(k, false);
    };
    std::function<void(BDD)> walk = [&](BDD node) {
      if (node == 0) return;
      if (node == 1) return expand_inputs(0);
      auto prop = static_cast<std::size_t>(bdd_var(node) / 2);
      fixed[prop] = 1;
      set(prop, false);
      walk(bdd_low(node));
      set(prop, true);
      walk(bdd_high(node));
      set(prop, false);
      fixed[prop] = 0;
    };
    walk(f.id());
    return found;
  }

  const SymbolicGame& game_;
  const WinningRegion& region_;
  std::vector<int> inputs_, outputs_, next_outputs_, all_;  // BuDDy variables, in declared order
  bdd next_z_;
  std::vector<bdd> not_env_liveness_;
  std::vector<std::vector<bdd>> next_y_;  // [j][r]: Y_j^r', or by cost the layer's moves_down
  std::vector<std::vector<std::vector<bdd>>> next_x_;
  // The states found so far, in BFS order, and the index from (valuation, goal) to state.
  std::vector<Key> valuations_;
  std::vector<std::size_t> goal_of_;
  std::vector<int> waits_for_;
  std::vector<std::vector<int>> successors_;
  std::vector<int> initial_;
  std::vector<std::unordered_map<Key, int>> by_goal_;
  // Successors by (j, r, i) and the node numbers of the restricted relations, which stay
  // referenced in pinned_: node numbers are canonical and survive reordering.
  using OptionsKey = std::tuple<std::size_t, std::size_t, std::size_t, BDD, BDD, BDD, BDD, BDD>;
  struct Successors {
    std::vector<int> successors;
    int waits_for = -1;
  };
  std::map<OptionsKey, Successors> successors_by_options_;
  std::vector<bdd> pinned_;
  std::size_t classes_reused_ = 0;
  const std::size_t max_size_;
  std::size_t states_ = 0, transitions_ = 0;
};

}  // namespace

ControllerTooLarge::ControllerTooLarge(std::size_t bound_, std::size_t states_, std::size_t transitions_)
    : std::runtime_error("the explicit controller has more than " + std::to_string(bound_) +
                         " states and transitions (" + std::to_string(states_) + " states and " +
                         std::to_string(transitions_) + " transitions built when extraction stopped)"),
      bound(bound_),
      states(states_),
      transitions(transitions_) {}

Controller extract_controller(const SymbolicGame& game, const WinningRegion& region, InitSemantics semantics,
                              std::size_t max_size) {
  if (static_cast<std::size_t>(game.spec.num_vars()) <= WordKeys::max_props)
    return Extractor<WordKeys>(game, region, max_size).run(semantics);
  return Extractor<ByteKeys>(game, region, max_size).run(semantics);
}

}  // namespace mnemo
