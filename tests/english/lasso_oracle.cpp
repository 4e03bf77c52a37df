#include "lasso_oracle.hpp"

#include <algorithm>
#include <functional>
#include <initializer_list>
#include <map>
#include <set>
#include <stdexcept>

namespace mnemo::english::oracle {

namespace {

Ltl node(LtlOp op, int var = -1, Ltl a = nullptr, Ltl b = nullptr) {
  auto n = std::make_shared<LtlNode>();
  n->op = op;
  n->var = var;
  n->a = std::move(a);
  n->b = std::move(b);
  return n;
}

// The lasso's word laid out as positions with one successor each: steps[loop_start..] repeat.
struct Word {
  std::vector<Step> steps;
  std::size_t loop_start = 0;
  std::size_t succ(std::size_t i) const { return i + 1 < steps.size() ? i + 1 : loop_start; }
};

// `unroll`: the loop written twice, the second copy looping, so that the position the loop returns
// to has one predecessor place (the loop's last), whichever way it is reached: "entered" then has
// one value per position.
Word word_of(const Lasso& lasso, bool unroll) {
  if (lasso.loop.empty()) throw std::invalid_argument("a lasso's loop is never empty");
  Word w;
  w.steps = lasso.prefix;
  if (unroll) w.steps.insert(w.steps.end(), lasso.loop.begin(), lasso.loop.end());
  w.loop_start = w.steps.size();
  w.steps.insert(w.steps.end(), lasso.loop.begin(), lasso.loop.end());
  return w;
}

std::vector<bool> eval(const Ltl& f, const Word& w) {
  const std::size_t n = w.steps.size();
  std::vector<bool> v(n);
  auto fix = [&](const std::vector<bool>& a, const std::vector<bool>& b, bool greatest) {
    // a U b (least, from false) or a W b (greatest, from true): v = b | (a & X v)
    std::vector<bool> r(n, greatest);
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t k = n; k-- > 0;) {
        bool x = b[k] || (a[k] && r[w.succ(k)]);
        if (x != r[k]) r[k] = x, changed = true;
      }
    }
    return r;
  };
  switch (f->op) {
    case LtlOp::True: return std::vector<bool>(n, true);
    case LtlOp::False: return std::vector<bool>(n, false);
    case LtlOp::In:
      for (std::size_t k = 0; k < n; ++k) v[k] = w.steps[k].place == f->var;
      return v;
    case LtlOp::Entered:
      // position 0 has no predecessor: being there counts as having entered (the template decides
      // whether position 0 matters at all)
      for (std::size_t k = 0; k < n; ++k) {
        bool before = k > 0 && w.steps[k - 1].place == f->var;
        v[k] = w.steps[k].place == f->var && !before;
      }
      return v;
    case LtlOp::Prop:
      for (std::size_t k = 0; k < n; ++k) {
        const auto& p = w.steps[k].props;
        v[k] = f->var >= 0 && static_cast<std::size_t>(f->var) < p.size() && p[static_cast<std::size_t>(f->var)];
      }
      return v;
    case LtlOp::Not: {
      auto a = eval(f->a, w);
      for (std::size_t k = 0; k < n; ++k) v[k] = !a[k];
      return v;
    }
    case LtlOp::And:
    case LtlOp::Or:
    case LtlOp::Implies: {
      auto a = eval(f->a, w), b = eval(f->b, w);
      for (std::size_t k = 0; k < n; ++k)
        v[k] = f->op == LtlOp::And ? (a[k] && b[k]) : f->op == LtlOp::Or ? (a[k] || b[k]) : (!a[k] || b[k]);
      return v;
    }
    case LtlOp::Next: {
      auto a = eval(f->a, w);
      for (std::size_t k = 0; k < n; ++k) v[k] = a[w.succ(k)];
      return v;
    }
    case LtlOp::Until: return fix(eval(f->a, w), eval(f->b, w), false);
    case LtlOp::WeakUntil: return fix(eval(f->a, w), eval(f->b, w), true);
    case LtlOp::Globally: return fix(eval(f->a, w), std::vector<bool>(n, false), true);
    case LtlOp::Finally: return fix(std::vector<bool>(n, true), eval(f->a, w), false);
  }
  throw std::logic_error("unknown LTL operator");
}

}  // namespace

Ltl l_true() { return node(LtlOp::True); }
Ltl l_false() { return node(LtlOp::False); }
Ltl in(int region) { return node(LtlOp::In, region); }
Ltl entered(int region) { return node(LtlOp::Entered, region); }
Ltl prop(int var) { return node(LtlOp::Prop, var); }
Ltl l_not(Ltl a) { return node(LtlOp::Not, -1, std::move(a)); }
Ltl l_and(Ltl a, Ltl b) { return node(LtlOp::And, -1, std::move(a), std::move(b)); }
Ltl l_and(const std::vector<Ltl>& parts) {
  Ltl r = l_true();
  for (const auto& p : parts) r = l_and(r, p);
  return r;
}
Ltl l_or(Ltl a, Ltl b) { return node(LtlOp::Or, -1, std::move(a), std::move(b)); }
Ltl l_implies(Ltl a, Ltl b) { return node(LtlOp::Implies, -1, std::move(a), std::move(b)); }
Ltl X(Ltl a) { return node(LtlOp::Next, -1, std::move(a)); }
Ltl U(Ltl a, Ltl b) { return node(LtlOp::Until, -1, std::move(a), std::move(b)); }
Ltl W(Ltl a, Ltl b) { return node(LtlOp::WeakUntil, -1, std::move(a), std::move(b)); }
Ltl G(Ltl a) { return node(LtlOp::Globally, -1, std::move(a)); }
Ltl F(Ltl a) { return node(LtlOp::Finally, -1, std::move(a)); }

std::string to_text(const Ltl& f, const std::vector<std::string>& names) {
  auto name = [&](int v) { return v >= 0 && static_cast<std::size_t>(v) < names.size() ? names[static_cast<std::size_t>(v)] : "?"; };
  // appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "(" + std::string chains
  auto join = [](std::initializer_list<std::string> pieces) {
    std::string out;
    for (const auto& p : pieces) out.append(p);
    return out;
  };
  auto bin = [&](const char* op) { return join({"(", to_text(f->a, names), " ", op, " ", to_text(f->b, names), ")"}); };
  switch (f->op) {
    case LtlOp::True: return "true";
    case LtlOp::False: return "false";
    case LtlOp::In: return name(f->var);
    case LtlOp::Entered: return join({"enter_", name(f->var)});
    case LtlOp::Prop: return name(f->var);
    case LtlOp::Not: return join({"!", to_text(f->a, names)});
    case LtlOp::And: return bin("&");
    case LtlOp::Or: return bin("|");
    case LtlOp::Implies: return bin("->");
    case LtlOp::Next: return join({"X ", to_text(f->a, names)});
    case LtlOp::Until: return bin("U");
    case LtlOp::WeakUntil: return bin("W");
    case LtlOp::Globally: return join({"G ", to_text(f->a, names)});
    case LtlOp::Finally: return join({"F ", to_text(f->a, names)});
  }
  return "?";
}

std::string to_text(const Lasso& lasso, const Vocabulary& vocabulary) {
  auto step = [&](const Step& s) {
    std::string out = s.place >= 0 ? vocabulary[s.place].name : "elsewhere";
    std::string on;
    for (std::size_t v = 0; v < s.props.size(); ++v)
      if (s.props[v]) {
        if (!on.empty()) on.append(",");
        on.append(vocabulary[static_cast<int>(v)].name);
      }
    out.append("{").append(on).append("}");
    return out;
  };
  std::string out;
  for (const auto& s : lasso.prefix) out.append(step(s)).append(" ");
  out.append("(");
  for (std::size_t k = 0; k < lasso.loop.size(); ++k) out.append(k ? " " : "").append(step(lasso.loop[k]));
  out.append(")^w");
  return out;
}

bool holds(const Ltl& f, const Lasso& lasso, int position) {
  Word w = word_of(lasso, true);
  auto v = eval(f, w);
  std::size_t k = 0;
  for (int i = 0; i < position; ++i) k = w.succ(k);
  return v[k];
}

bool entry_counts_within_one(const Lasso& lasso, const std::vector<int>& places, int position) {
  Word w = word_of(lasso, true);
  std::size_t k = 0;
  for (int i = 0; i < position; ++i) k = w.succ(k);
  std::vector<int> counts(places.size(), 0);
  std::set<std::pair<std::size_t, std::vector<int>>> seen;
  while (seen.emplace(k, counts).second) {
    // position k's predecessor: k - 1, also at the loop's start (the unrolled word's loop comes
    // back from a step with the same place as the one before its start)
    const int before = k > 0 ? w.steps[k - 1].place : -2;
    for (std::size_t p = 0; p < places.size(); ++p)
      if (w.steps[k].place == places[p] && before != places[p]) ++counts[p];
    auto [lo, hi] = std::minmax_element(counts.begin(), counts.end());
    if (*hi - *lo > 1) return false;
    int low = *lo;
    for (int& c : counts) c -= low;
    k = w.succ(k);
  }
  return true;
}

bool extendable(const Translation& translation, const Lasso& lasso) {
  const Vocabulary& vocabulary = translation.vocabulary;
  const int n = static_cast<int>(vocabulary.propositions().size());
  std::vector<int> memories, regions;
  for (int v = 0; v < n; ++v) {
    if (vocabulary[v].kind == PropKind::Memory) memories.push_back(v);
    if (vocabulary[v].kind == PropKind::Region) regions.push_back(v);
  }
  if (memories.size() > 60) throw std::invalid_argument("too many memory propositions for the explicit product");
  std::vector<Formula> init, trans, liveness;
  for (const auto& s : translation.sentences)
    for (const auto& r : s.requirements) {
      if (r.part == Part::EnvInit || r.part == Part::SysInit) init.push_back(r.formula);
      if (r.part == Part::EnvTrans || r.part == Part::SysTrans) trans.push_back(r.formula);
      if (r.part == Part::EnvLiveness || r.part == Part::SysLiveness) liveness.push_back(r.formula);
    }
  // The transition's conjuncts by the last memory whose next value they read (0: none), so that the
  // next memory values are chosen one at a time and a choice is given up as soon as a conjunct
  // over the memories chosen so far fails: memories defined from the ones before them (Table I's
  // updates) leave one choice at each step instead of 2^k.
  std::vector<int> position(static_cast<std::size_t>(n), -1);
  for (std::size_t k = 0; k < memories.size(); ++k) position[static_cast<std::size_t>(memories[k])] = static_cast<int>(k);
  auto by_depth = [&](const std::vector<Formula>& formulas, bool primed_memories) {
    std::vector<std::vector<CompiledFormula>> checks(memories.size() + 1);
    for (const auto& f : formulas)
      for (const auto& c : top_level_conjuncts(f)) {
        int depth = 0;
        for_each_atom(c, [&](int var, bool primed) {
          if (primed == primed_memories && position[static_cast<std::size_t>(var)] >= 0)
            depth = std::max(depth, position[static_cast<std::size_t>(var)] + 1);
        });
        checks[static_cast<std::size_t>(depth)].emplace_back(c);
      }
    return checks;
  };
  // Initial formulas read memories now, transitions next (and now, all known).
  const auto initial_checks = by_depth(init, false), checks = by_depth(trans, true);
  std::vector<CompiledFormula> goals;
  for (const auto& g : liveness) goals.emplace_back(g);

  Word w = word_of(lasso, false);
  auto state = [&](std::size_t pos, std::size_t mem) {
    std::vector<bool> s(static_cast<std::size_t>(n), false);
    const Step& step = w.steps[pos];
    for (std::size_t v = 0; v < step.props.size() && v < s.size(); ++v) {
      PropKind kind = vocabulary[static_cast<int>(v)].kind;
      if (kind == PropKind::Sensor || kind == PropKind::Action || kind == PropKind::Custom) s[v] = step.props[v];
    }
    for (int r : regions) s[static_cast<std::size_t>(r)] = step.place == r;
    if (vocabulary.stay() >= 0) s[static_cast<std::size_t>(vocabulary.stay())] = step.place == w.steps[w.succ(pos)].place;
    for (std::size_t k = 0; k < memories.size(); ++k) s[static_cast<std::size_t>(memories[k])] = (mem >> k) & 1;
    return s;
  };
  // Every memory valuation `mem` of `target` (a state of its position) allowed by `checks`, chosen
  // one memory at a time: a choice is given up as soon as a conjunct over the memories chosen so
  // far fails, so memories defined from the ones before them (Table I's updates) leave one choice
  // at each step instead of 2^k.
  auto valuations_of = [&](const std::vector<std::vector<CompiledFormula>>& by, const std::vector<bool>& now,
                           std::vector<bool>& target, bool target_is_now, const std::function<void(std::size_t)>& found) {
    std::function<void(std::size_t, std::size_t)> choose = [&](std::size_t depth, std::size_t mem) {
      for (const auto& c : by[depth])
        if (!(target_is_now ? c(target, target) : c(now, target))) return;
      if (depth == memories.size()) return found(mem);
      const auto var = static_cast<std::size_t>(memories[depth]);
      for (std::size_t bit = 0; bit < 2; ++bit) {
        target[var] = bit != 0;
        choose(depth + 1, mem | (bit << depth));
      }
      target[var] = false;
    };
    choose(0, 0);
  };

  // Forward search from the initial nodes; nodes (position, memories) numbered as found.
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> number;
  std::vector<std::pair<std::size_t, std::size_t>> node_of;
  std::vector<std::vector<std::size_t>> edges;
  std::vector<std::size_t> work;
  auto reach = [&](std::size_t pos, std::size_t mem) {
    auto [it, fresh] = number.emplace(std::make_pair(pos, mem), node_of.size());
    if (fresh) node_of.emplace_back(pos, mem), edges.emplace_back(), work.push_back(it->second);
    return it->second;
  };
  {
    auto first = state(0, 0);
    valuations_of(initial_checks, first, first, true, [&](std::size_t mem) { reach(0, mem); });
  }
  while (!work.empty()) {
    std::size_t id = work.back();
    work.pop_back();
    auto [pos, mem] = node_of[id];
    std::size_t next = w.succ(pos);
    auto now = state(pos, mem);
    auto target = state(next, 0);
    std::vector<std::size_t> found;
    valuations_of(checks, now, target, false, [&](std::size_t m) { found.push_back(m); });
    for (std::size_t m : found) {
      std::size_t to = reach(next, m);
      edges[id].push_back(to);
    }
  }
  const std::size_t nodes = node_of.size();

  // Strongly connected parts of the reached graph (Tarjan, iteratively).
  std::vector<int> index(nodes, -1), low(nodes, 0), part(nodes, -1);
  std::vector<char> on_stack(nodes, 0);
  std::vector<std::size_t> stack;
  int counter = 0, parts = 0;
  for (std::size_t root = 0; root < nodes; ++root) {
    if (index[root] >= 0) continue;
    std::vector<std::pair<std::size_t, std::size_t>> calls{{root, 0}};
    index[root] = low[root] = counter++;
    stack.push_back(root), on_stack[root] = 1;
    while (!calls.empty()) {
      auto& [v, e] = calls.back();
      if (e < edges[v].size()) {
        std::size_t u = edges[v][e++];
        if (index[u] < 0) {
          index[u] = low[u] = counter++;
          stack.push_back(u), on_stack[u] = 1;
          calls.emplace_back(u, 0);
        } else if (on_stack[u]) {
          low[v] = std::min(low[v], index[u]);
        }
        continue;
      }
      std::size_t done = v;
      calls.pop_back();
      if (!calls.empty()) low[calls.back().first] = std::min(low[calls.back().first], low[done]);
      if (low[done] == index[done]) {
        for (std::size_t u = SIZE_MAX; u != done;) {
          u = stack.back();
          stack.pop_back(), on_stack[u] = 0;
          part[u] = parts;
        }
        ++parts;
      }
    }
  }

  // A part with an edge inside it for every liveness (an edge inside at all when there is none).
  std::vector<std::vector<char>> met(static_cast<std::size_t>(parts), std::vector<char>(goals.size(), 0));
  std::vector<char> cyclic(static_cast<std::size_t>(parts), 0);
  for (std::size_t id = 0; id < nodes; ++id) {
    std::vector<bool> now;
    for (std::size_t to : edges[id]) {
      if (part[to] != part[id]) continue;
      auto p = static_cast<std::size_t>(part[id]);
      cyclic[p] = 1;
      if (now.empty()) now = state(node_of[id].first, node_of[id].second);
      auto next = state(node_of[to].first, node_of[to].second);
      for (std::size_t g = 0; g < goals.size(); ++g)
        if (!met[p][g] && goals[g](now, next)) met[p][g] = 1;
    }
  }
  for (std::size_t p = 0; p < static_cast<std::size_t>(parts); ++p)
    if (cyclic[p] && std::all_of(met[p].begin(), met[p].end(), [](char c) { return c != 0; })) return true;
  return false;
}

}  // namespace mnemo::english::oracle
