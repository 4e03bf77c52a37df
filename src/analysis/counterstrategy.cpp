#include "analysis/counterstrategy.hpp"

#include <deque>
#include <map>
#include <tuple>

#include "analysis/game_checks.hpp"

namespace mnemo::analysis {

namespace {

// One layer W_{k+1} \ W_k of the environment's fixpoint: per system goal j its V and U-layers.
struct Layer {
  std::vector<bdd> v;                             // v[j] = V_{k,j}
  std::vector<std::vector<std::vector<bdd>>> u;   // u[j][i][l] = U_{k,j,i}^l, u[..][..][0] = false
};

struct EnvFixpoint {
  std::vector<bdd> w;        // w[0] = false, w[k+1] = W_k | \/_j V_{k,j}
  std::vector<Layer> layers;
};

EnvFixpoint environment_fixpoint(const SymbolicGame& g) {
  EnvFixpoint f;
  f.w.push_back(bddfalse);
  for (;;) {
    const bdd lower = g.prime(f.w.back());
    Layer layer;
    for (const bdd& goal : g.sys_liveness) {
      bdd v = bddtrue;
      std::vector<std::vector<bdd>> us;
      for (;;) {
        const bdd blocked = (bdd_not(goal) | lower) & g.prime(v);
        bdd next_v = bddtrue;
        us.clear();
        for (const bdd& assumption : g.env_liveness) {
          std::vector<bdd> u{bddfalse};
          for (;;) {
            bdd next_u = epre(g, blocked & (assumption | g.prime(u.back())));
            if (next_u == u.back()) break;
            u.push_back(next_u);
          }
          next_v &= u.back();
          us.push_back(std::move(u));
        }
        if (next_v == v) break;
        v = next_v;
      }
      layer.v.push_back(v);
      layer.u.push_back(std::move(us));
    }
    bdd next_w = f.w.back();
    for (const bdd& v : layer.v) next_w |= v;
    if (next_w == f.w.back()) break;
    f.w.push_back(next_w);
    f.layers.push_back(std::move(layer));
  }
  return f;
}

// Valuations <-> BDDs over the current (or next) copies of chosen propositions.
bdd cube_of(const std::vector<int>& props, const std::vector<bool>& values, bool primed) {
  bdd c = bddtrue;
  for (int k : props) {
    bdd x = bdd_ithvar(primed ? BddManager::primed(k) : BddManager::unprimed(k));
    c &= values[static_cast<std::size_t>(k)] ? x : !x;
  }
  return c;
}

// The least assignment of `props` (declared order, false first) satisfying f, written into values.
void least(const bdd& f, const std::vector<int>& props, bool primed, std::vector<bool>& values) {
  bdd rest = f;
  for (int k : props) {
    bdd x = bdd_ithvar(primed ? BddManager::primed(k) : BddManager::unprimed(k));
    bool one = (rest & !x) == bddfalse;
    values[static_cast<std::size_t>(k)] = one;
    rest &= one ? x : !x;
  }
}

// Every assignment of `props` satisfying f (f reads no other free variable), in lexicographic order.
void all(const bdd& f, const std::vector<int>& props, bool primed, std::size_t at, std::vector<bool>& values,
         std::vector<std::vector<bool>>& out, std::size_t cap) {
  if (f == bddfalse || out.size() >= cap) return;
  if (at == props.size()) {
    out.push_back(values);
    return;
  }
  int k = props[at];
  bdd x = bdd_ithvar(primed ? BddManager::primed(k) : BddManager::unprimed(k));
  for (bool value : {false, true}) {
    values[static_cast<std::size_t>(k)] = value;
    all(bdd_restrict(f, value ? x : !x), props, primed, at + 1, values, out, cap);
  }
}

bool contains(const bdd& set, const bdd& point) { return (set & point) != bddfalse; }

}  // namespace

Counterstrategy extract_counterstrategy(SentenceGame& sg, std::size_t max_states) {
  SymbolicGame& g = sg.game();
  const Gr1Spec& spec = sg.problem().spec;
  const std::vector<int> inputs = spec.inputs(), outputs = spec.outputs();
  std::vector<int> everything(static_cast<std::size_t>(spec.num_vars()));
  for (int k = 0; k < spec.num_vars(); ++k) everything[static_cast<std::size_t>(k)] = k;
  const EnvFixpoint f = environment_fixpoint(g);
  const bdd winning = f.w.back();

  Counterstrategy result;
  Controller& a = result.automaton;
  a.variables = spec.names();
  a.num_inputs = inputs.size();

  auto rank_of = [&](const bdd& point) {
    for (std::size_t k = 0; k < f.layers.size(); ++k)
      if (contains(f.w[k + 1], point)) return k;
    return f.layers.size();  // not winning for the environment (cannot happen on a strategy's play)
  };
  auto first_goal = [&](std::size_t k, const bdd& point) {
    for (std::size_t j = 0; j < f.layers[k].v.size(); ++j)
      if (contains(f.layers[k].v[j], point)) return j;
    return std::size_t{0};
  };

  struct Key {
    std::vector<bool> v;
    std::size_t i, j;
    bool operator<(const Key& o) const { return std::tie(v, i, j) < std::tie(o.v, o.i, o.j); }
  };
  std::map<Key, int> index;
  std::deque<Key> todo;
  auto state_of = [&](const std::vector<bool>& v, std::size_t i, std::size_t j) {
    Key key{v, i, j};
    auto found = index.find(key);
    if (found != index.end()) return found->second;
    int id = static_cast<int>(a.states.size());
    std::string rank = "(";
    rank += std::to_string(i);
    rank += ',';
    rank += std::to_string(j);
    rank += ')';
    a.states.push_back({v, rank, {}});
    index.emplace(key, id);
    todo.push_back(key);
    return id;
  };
  auto enter = [&](const std::vector<bool>& v) {
    const bdd point = cube_of(everything, v, false);
    std::size_t k = rank_of(point);
    return state_of(v, 0, k < f.layers.size() ? first_goal(k, point) : 0);
  };

  // Initial states.
  std::vector<bool> v0(static_cast<std::size_t>(spec.num_vars()), false);
  if (sg.problem().semantics == InitSemantics::Robotics) {
    const bdd losing = g.env_init & g.sys_init & winning;
    if (losing != bddfalse) {
      least(losing, everything, false, v0);
      a.initial.push_back(enter(v0));
    }
  } else {
    const bdd losing_inputs = g.env_init & bdd_forall(g.sys_init >> winning, g.outputs);
    if (losing_inputs != bddfalse) {
      least(losing_inputs, inputs, false, v0);
      std::vector<std::vector<bool>> starts;
      all(bdd_restrict(g.sys_init, cube_of(inputs, v0, false)), outputs, false, 0, v0, starts, max_states);
      for (const auto& s : starts) a.initial.push_back(enter(s));
    }
  }

  while (!todo.empty()) {
    if (a.states.size() >= max_states) {
      result.truncated = true;
      break;
    }
    Key key = todo.front();
    todo.pop_front();
    const int id = index.at(key);
    const bdd here = cube_of(everything, key.v, false);
    const std::size_t k = rank_of(here);
    if (k >= f.layers.size()) continue;  // defensive: the system would win here
    const Layer& layer = f.layers[k];
    const std::size_t j = key.j, i = key.i;
    const auto& u = layer.u[j][i];
    std::size_t l = 1;
    while (l < u.size() && !contains(u[l], here)) ++l;
    if (l >= u.size()) continue;  // defensive
    const bdd target = (bdd_not(g.sys_liveness[j]) | g.prime(f.w[k])) & g.prime(layer.v[j]) &
                       (g.env_liveness[i] | g.prime(u[l - 1]));
    const bdd choices = bdd_restrict(g.env_trans & bdd_forall(g.sys_trans >> target, g.next_outputs), here);
    std::vector<bool> next = key.v;
    least(choices, inputs, true, next);
    const bdd move = cube_of(inputs, next, true);
    std::vector<std::vector<bool>> responses;
    all(bdd_restrict(bdd_restrict(g.sys_trans, here), move), outputs, true, 0, next, responses, max_states);
    std::vector<int> successors;
    for (const auto& v2 : responses) {
      const bdd there = cube_of(everything, v2, false);
      const std::size_t k2 = rank_of(there);
      int s;
      if (k2 < k) {
        s = state_of(v2, 0, first_goal(k2, there));
      } else {
        const bool met = contains(bdd_restrict(g.env_liveness[i], here), cube_of(everything, v2, true));
        s = state_of(v2, met ? (i + 1) % g.env_liveness.size() : i, j);
      }
      successors.push_back(s);
    }
    if (successors.empty()) result.dead_end_moves[id] = next;
    a.states[static_cast<std::size_t>(id)].successors = std::move(successors);
  }
  return result;
}

}  // namespace mnemo::analysis
