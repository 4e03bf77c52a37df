#include "analysis/best_play.hpp"

#include <algorithm>
#include <climits>
#include <cstdint>
#include <map>
#include <set>
#include <tuple>

#include "formula/formula.hpp"

namespace mnemo::analysis {

namespace {

// Enumerating the outputs of a state is what makes the reasons exact; past this many output bits
// the play is still told, its reasons left out.
constexpr std::size_t kMaxEnumeratedOutputs = 16;

using Valuation = std::vector<bool>;

bdd cube_of(const Valuation& v) {
  bdd c = bddtrue;
  for (std::size_t k = 0; k < v.size(); ++k) {
    bdd x = bdd_ithvar(BddManager::unprimed(static_cast<int>(k)));
    c &= v[k] ? x : !x;
  }
  return c;
}

std::string line_of(const UserSentence& s) { return "line " + std::to_string(s.where.line); }

class Player {
 public:
  explicit Player(SentenceGame& game) : game_(game), p_(game.problem()), spec_(p_.spec) {
    inputs_ = spec_.inputs();
    outputs_ = spec_.outputs();
    for (const auto& m : p_.memories) memory_words_[m.var] = m.remembers;
    for (Part part : {Part::EnvInit, Part::SysInit, Part::EnvTrans, Part::SysTrans})
      for (const auto& r : spec_[part]) compiled_[static_cast<std::size_t>(part)].emplace_back(r.formula);
    for (const auto& r : spec_[Part::SysLiveness]) goals_.emplace_back(r.formula);
    for (const auto& r : spec_[Part::SysTrans]) relaxed_.push_back(r.origin < 0 || defines_memory(r.formula));
  }

  bool enumerable() const { return outputs_.size() <= kMaxEnumeratedOutputs && inputs_.size() <= kMaxEnumeratedOutputs; }

  // Layers D_0 = pre(J), D_{k+1} = D_k | pre(D_k') of the relaxed, cooperative game.
  const std::vector<bdd>& layers(int goal) {
    auto found = layers_.find(goal);
    if (found != layers_.end()) return found->second;
    SymbolicGame& g = game_.game();
    bdd relaxed = g.env_trans;
    for (std::size_t q = 0; q < relaxed_.size(); ++q)
      if (relaxed_[q]) relaxed &= game_.requirement(Part::SysTrans, q);
    const bdd next = g.next_inputs & g.next_outputs;
    const bdd j = goal >= 0 ? game_.requirement(Part::SysLiveness, static_cast<std::size_t>(goal)) : bddtrue;
    std::vector<bdd> d{bdd_appex(relaxed, j, bddop_and, next)};
    for (;;) {
      bdd more = d.back() | bdd_appex(relaxed, g.prime(d.back()), bddop_and, next);
      if (more == d.back()) break;
      d.push_back(more);
    }
    return layers_.emplace(goal, std::move(d)).first->second;
  }

  int distance(int goal, const Valuation& v) {
    const auto& d = layers(goal);
    const bdd point = cube_of(v);
    for (std::size_t k = 0; k < d.size(); ++k)
      if ((d[k] & point) != bddfalse) return static_cast<int>(k);
    return -1;
  }

  static long score(int distance) { return distance < 0 ? LONG_MAX : distance; }

  bool holds(Part part, std::size_t q, const Valuation& a, const Valuation& b) const {
    return compiled_[static_cast<std::size_t>(part)][q](a, b);
  }
  bool all_hold(Part part, const Valuation& a, const Valuation& b) const {
    for (std::size_t q = 0; q < compiled_[static_cast<std::size_t>(part)].size(); ++q)
      if (!holds(part, q, a, b)) return false;
    return true;
  }

  // Every valuation with `base`'s values outside `vars` and any values on them.
  static std::vector<Valuation> assignments(const Valuation& base, const std::vector<int>& vars) {
    std::vector<Valuation> out;
    for (unsigned long m = 0; m < (1UL << vars.size()); ++m) {
      Valuation v = base;
      for (std::size_t k = 0; k < vars.size(); ++k) v[static_cast<std::size_t>(vars[k])] = (m >> k) & 1;
      out.push_back(std::move(v));
    }
    return out;
  }

  std::string place(const Valuation& v) const {
    if (!p_.regions.empty()) {
      std::string r = p_.region_of(v);
      return r.empty() ? "no region" : r;
    }
    std::string on;
    for (int k : outputs_)
      if (v[static_cast<std::size_t>(k)]) on += (on.empty() ? "" : ", ") + spec_.variables[static_cast<std::size_t>(k)].name;
    return on.empty() ? "every output false" : on + " true";
  }

  bool same_place(const Valuation& a, const Valuation& b) const {
    if (!p_.regions.empty()) return p_.region_of(a) == p_.region_of(b);
    return std::all_of(outputs_.begin(), outputs_.end(), [&](int k) { return a[static_cast<std::size_t>(k)] == b[static_cast<std::size_t>(k)]; });
  }

  int output_changes(const Valuation& a, const Valuation& b) const {
    int n = 0;
    for (int k : outputs_) n += a[static_cast<std::size_t>(k)] != b[static_cast<std::size_t>(k)];
    return n;
  }

  // The answer the robot takes: the closest to `goal`, then to `second` (-2: none), then the one
  // changing the fewest outputs.
  std::size_t choose(int goal, int second, const Valuation& here, const std::vector<Valuation>& answers) {
    std::size_t best = 0;
    std::tuple<long, long, int> best_key{LONG_MAX, LONG_MAX, INT_MAX};
    for (std::size_t k = 0; k < answers.size(); ++k) {
      std::tuple<long, long, int> key{score(distance(goal, answers[k])), second < -1 ? 0 : score(distance(second, answers[k])),
                                      output_changes(here, answers[k])};
      if (key < best_key) {
        best = k;
        best_key = key;
      }
    }
    return best;
  }

  std::vector<std::string> options(const std::vector<Valuation>& answers) const {
    std::vector<std::string> out;
    for (const auto& v : answers) {
      std::string o = place(v);
      if (std::find(out.begin(), out.end(), o) == out.end()) out.push_back(o);
    }
    return out;
  }

  // Why no answer closer than `chosen` (or, at a dead end, no answer at all) could be taken: per
  // place, the versions of the move that break the fewest of the user's requirements, and those
  // requirements; the reasons merged over the places they forbid.
  std::vector<Citation> why_not_better(int goal, const Valuation& here, const Valuation& move, const Valuation* chosen) {
    std::vector<Citation> out;
    if (!enumerable()) return out;
    const long bar = chosen ? score(distance(goal, *chosen)) : LONG_MAX;
    std::map<std::string, std::pair<std::size_t, std::vector<std::pair<Valuation, std::vector<std::size_t>>>>> best;
    for (Valuation& w : assignments(move, outputs_)) {
      std::vector<std::size_t> broken;
      bool background = true;
      for (std::size_t q = 0; q < relaxed_.size() && background; ++q)
        if (!holds(Part::SysTrans, q, here, w)) {
          if (relaxed_[q]) background = false;
          else broken.push_back(q);
        }
      if (!background || broken.empty()) continue;
      if (chosen && (score(distance(goal, w)) >= bar || same_place(w, *chosen))) continue;
      auto& [fewest, versions] = best.try_emplace(place(w), SIZE_MAX, std::vector<std::pair<Valuation, std::vector<std::size_t>>>{})
                                     .first->second;
      if (broken.size() < fewest) {
        fewest = broken.size();
        versions.clear();
      }
      if (broken.size() == fewest) versions.emplace_back(std::move(w), std::move(broken));
    }
    std::vector<Reason> reasons;
    std::vector<std::vector<std::string>> places;
    for (const auto& [where, entry] : best)
      for (const auto& [w, broken] : entry.second)
        for (std::size_t q : broken) {
          Reason r = reason(q, here, w);
          if (r.sentence < 0) continue;
          auto same = std::find(reasons.begin(), reasons.end(), r);
          if (same == reasons.end()) {
            reasons.push_back(r);
            places.push_back({where});
          } else if (auto& ps = places[static_cast<std::size_t>(same - reasons.begin())]; std::find(ps.begin(), ps.end(), where) == ps.end()) {
            ps.push_back(where);
          }
        }
    for (std::size_t k = 0; k < reasons.size(); ++k) out.push_back({reasons[k].sentence, words(reasons[k], places[k])});
    return out;
  }

  std::vector<Citation> start_citations() const {
    // The sentences that are initial conditions only ("Robot starts in lobby").
    std::vector<int> init_only(p_.sentences.size(), 0);
    for (Part part : kAllParts)
      for (const auto& r : spec_[part])
        if (r.origin >= 0) {
          int& mark = init_only[static_cast<std::size_t>(r.origin)];
          const bool init = part == Part::EnvInit || part == Part::SysInit;
          mark = mark == -1 || !init ? -1 : 1;
        }
    std::vector<Citation> out;
    for (std::size_t s = 0; s < init_only.size(); ++s)
      if (init_only[s] == 1) out.push_back({static_cast<int>(s), line_of(p_.sentences[s]) + ": " + p_.sentences[s].text});
    return out;
  }

  std::vector<int> unmet(const std::vector<PlayStep>& steps, std::size_t from) const {
    std::vector<int> out;
    for (std::size_t j = 0; j < goals_.size(); ++j) {
      bool met = false;
      for (std::size_t k = from; k + 1 < steps.size() && !met; ++k) met = goals_[j](steps[k].valuation, steps[k + 1].valuation);
      if (!met) out.push_back(static_cast<int>(j));
    }
    return out;
  }

  Refusal refusal(const Valuation& here, const Valuation& w) const {
    Refusal out;
    for (std::size_t q = 0; q < relaxed_.size(); ++q) {
      if (holds(Part::SysTrans, q, here, w)) continue;
      if (relaxed_[q]) {
        out.background = true;
        continue;
      }
      const Reason r = reason(q, here, w);
      if (r.sentence < 0) continue;
      Citation c{r.sentence, words(r, {place(w)})};
      if (std::none_of(out.why.begin(), out.why.end(), [&](const Citation& o) { return o.words == c.words; }))
        out.why.push_back(std::move(c));
    }
    return out;
  }

  const std::vector<int>& inputs() const { return inputs_; }
  const std::vector<int>& outputs() const { return outputs_; }
  const Problem& problem() const { return p_; }

 private:
  // `m' <-> ...` for a memory proposition m: what the memory means, not a prohibition.
  bool defines_memory(const Formula& f) const {
    if (!f || f->op != Op::Iff || !f->lhs || f->lhs->op != Op::Atom || !f->lhs->primed) return false;
    return memory_words_.count(f->lhs->var) > 0;
  }

  // What forbids w after `here` in requirement q: its sentence, the kind of prohibition and the
  // proposition whose flip would lift it.
  enum class Kind { Plain, Stay, Memory, NotYet, Sensor };
  struct Reason {
    int sentence = -1;
    Kind kind = Kind::Plain;
    std::string trigger;
    bool operator==(const Reason& o) const { return sentence == o.sentence && kind == o.kind && trigger == o.trigger; }
  };

  Reason reason(std::size_t q, const Valuation& here, const Valuation& w) const {
    const int s = spec_[Part::SysTrans][q].origin;
    if (s < 0) return {};
    auto name = [&](int k) { return spec_.variables[static_cast<std::size_t>(k)].name; };
    // A stay there: the requirement allows w only in the region the robot is in.
    bool stay = false;
    if (!p_.regions.empty() && p_.region_of(w) != p_.region_of(here)) {
      Valuation staying = w;
      for (int b : p_.region_bits) staying[static_cast<std::size_t>(b)] = here[static_cast<std::size_t>(b)];
      stay = holds(Part::SysTrans, q, here, staying);
      for (std::size_t code = 0; code < p_.regions.size() && stay; ++code) {
        Valuation elsewhere = w;
        p_.set_region(elsewhere, code);
        if (p_.region_of(elsewhere) != p_.region_of(here) && holds(Part::SysTrans, q, here, elsewhere)) stay = false;
      }
    }
    // The trigger: one sensor (sensed now, or before) or memory whose flip lifts the prohibition.
    Reason r{s, stay ? Kind::Stay : Kind::Plain, ""};
    for (int k : inputs_) {
      Valuation flipped = w;
      flipped[static_cast<std::size_t>(k)] = !flipped[static_cast<std::size_t>(k)];
      if (holds(Part::SysTrans, q, here, flipped)) {
        r.trigger = name(k) + (w[static_cast<std::size_t>(k)] ? " was sensed" : " was not sensed");
        if (!stay) r.kind = Kind::Sensor;
        return r;
      }
    }
    for (std::size_t pass = 0; pass < 2; ++pass)
      for (int k : pass == 0 ? inputs_ : outputs_) {
        if (pass == 1 && !memory_words_.count(k)) continue;
        Valuation flipped = here;
        flipped[static_cast<std::size_t>(k)] = !flipped[static_cast<std::size_t>(k)];
        if (!holds(Part::SysTrans, q, flipped, w)) continue;
        const bool on = here[static_cast<std::size_t>(k)];
        if (pass == 0) {
          r.trigger = name(k) + (on ? " was sensed" : " was not sensed");
          if (!stay) r.kind = Kind::Sensor;
        } else {
          r.trigger = memory_words_.at(k);
          if (!stay) r.kind = on ? Kind::Memory : Kind::NotYet;
        }
        return r;
      }
    return r;
  }

  std::string words(const Reason& r, const std::vector<std::string>& places) const {
    const UserSentence& u = p_.sentences[static_cast<std::size_t>(r.sentence)];
    const std::string line = line_of(u);
    std::vector<std::string> ps = places;
    std::string where;
    for (std::size_t k = 0; k < ps.size(); ++k) where += (k == 0 ? "" : k + 1 == ps.size() ? " and " : ", ") + ps[k];
    const bool many = ps.size() > 1;
    switch (r.kind) {
      case Kind::Stay:
        return (r.trigger.empty() ? "" : r.trigger + ", so ") + "the robot stays where it is (" + line + ": " + u.text + ")";
      case Kind::Memory: return r.trigger + ", so " + line + " forbids " + where + " from now on (" + u.text + ")";
      case Kind::NotYet: return "until " + r.trigger + ", " + line + " forbids " + where + " (" + u.text + ")";
      case Kind::Sensor: return r.trigger + ", so " + line + " forbids " + where + " (" + u.text + ")";
      case Kind::Plain: break;
    }
    return where + (many ? " are" : " is") + " forbidden by " + line + ": " + u.text;
  }

  SentenceGame& game_;
  const Problem& p_;
  const Gr1Spec& spec_;
  std::vector<int> inputs_, outputs_;
  std::map<int, std::string> memory_words_;
  std::array<std::vector<CompiledFormula>, 4> compiled_;  // EnvInit, SysInit, EnvTrans, SysTrans
  std::vector<CompiledFormula> goals_;
  std::vector<bool> relaxed_;  // per system safety requirement: background or a memory's definition
  std::map<int, std::vector<bdd>> layers_;
};

// The goal a counterstrategy state's rank "(i,j)" says the environment blocks from there, as an
// index into spec[SysLiveness]; `fallback` when the rank names none.
int ranked_goal(SentenceGame& game, const std::string& rank, int fallback) {
  const std::size_t comma = rank.find(',');
  if (comma == std::string::npos) return fallback;
  const std::size_t j = std::stoul(rank.substr(comma + 1));
  const auto& goals = game.sys_goal_requirements();
  return j < goals.size() && goals[j] >= 0 ? goals[j] : fallback;
}

}  // namespace

Refusal refusal(SentenceGame& game, const std::vector<bool>& here, const std::vector<bool>& move) {
  return Player(game).refusal(here, move);
}

int blocked_goal(SentenceGame& game, const std::string& rank, int fallback) { return ranked_goal(game, rank, fallback); }

int relaxed_distance(SentenceGame& game, int goal, const std::vector<bool>& valuation) {
  Player player(game);
  return player.distance(goal, valuation);
}

BestPlay best_play(SentenceGame& game, const Counterstrategy& cs, int goal, std::size_t max_steps) {
  Player player(game);
  const Problem& p = player.problem();
  const Controller& a = cs.automaton;
  std::vector<int> column(static_cast<std::size_t>(p.spec.num_vars()), -1);
  for (int k = 0; k < p.spec.num_vars(); ++k)
    if (auto c = a.column(p.spec.variables[static_cast<std::size_t>(k)].name)) column[static_cast<std::size_t>(k)] = *c;
  auto valuation = [&](int state) {
    Valuation v(column.size(), false);
    for (std::size_t k = 0; k < column.size(); ++k)
      if (column[k] >= 0) v[k] = a.states[static_cast<std::size_t>(state)].valuation[static_cast<std::size_t>(column[k])];
    return v;
  };

  auto pursued = [&](int state) { return ranked_goal(game, a.states[static_cast<std::size_t>(state)].rank, goal); };
  BestPlay play;
  play.goal = goal;
  play.start = player.start_citations();
  if (a.initial.empty()) {
    play.no_start = true;
    return play;
  }
  std::vector<Valuation> starts;
  for (int s : a.initial) starts.push_back(valuation(s));
  const int first_goal = goal >= 0 ? goal : pursued(a.initial.front());
  int state = a.initial[player.choose(first_goal, pursued(a.initial.front()), starts.front(), starts)];
  PlayStep first;
  first.valuation = valuation(state);
  first.state = state;
  first.goal = first_goal;
  first.options = player.options(starts);
  first.distance = player.distance(first_goal, first.valuation);
  play.steps.push_back(first);
  std::map<int, std::size_t> seen{{state, 0}};
  for (std::size_t step = 0; step < max_steps; ++step) {
    const auto& succ = a.states[static_cast<std::size_t>(state)].successors;
    const Valuation here = valuation(state);
    const int g = goal >= 0 ? goal : pursued(state);
    if (succ.empty()) {
      play.dead_end = true;
      auto move = cs.dead_end_moves.find(state);
      play.dead_end_move = here;
      if (move != cs.dead_end_moves.end())
        for (int k : player.inputs()) play.dead_end_move[static_cast<std::size_t>(k)] = move->second[static_cast<std::size_t>(k)];
      play.dead_end_why = player.why_not_better(g, here, play.dead_end_move, nullptr);
      return play;
    }
    std::vector<Valuation> answers;
    for (int s : succ) answers.push_back(valuation(s));
    const std::size_t pick = player.choose(g, pursued(state), here, answers);
    PlayStep next;
    next.valuation = answers[pick];
    next.state = succ[pick];
    next.goal = g;
    next.options = player.options(answers);
    next.distance = player.distance(g, next.valuation);
    next.stands_still = player.same_place(here, next.valuation);
    next.why = player.why_not_better(g, here, next.valuation, &next.valuation);
    state = next.state;
    play.steps.push_back(std::move(next));
    if (auto [at, fresh] = seen.emplace(state, play.steps.size() - 1); !fresh) {
      play.loop_start = static_cast<int>(at->second);
      play.unmet_goals = player.unmet(play.steps, at->second);
      return play;
    }
  }
  play.truncated = true;
  return play;
}

BestPlay best_passive_run(SentenceGame& game, int goal, std::size_t max_steps) {
  Player player(game);
  const Problem& p = player.problem();
  BestPlay play;
  play.passive = true;
  play.goal = goal;
  play.start = player.start_citations();
  if (!player.enumerable()) {
    play.truncated = true;
    return play;
  }
  const Valuation none(static_cast<std::size_t>(p.spec.num_vars()), false);
  // The least input (declared order, as counterstrategy.hpp) allowing some answer.
  auto answers_to = [&](const Valuation& here, const Valuation& move, bool initial) {
    std::vector<Valuation> out;
    for (Valuation& w : Player::assignments(move, player.outputs()))
      if (initial ? player.all_hold(Part::SysInit, w, none) && player.all_hold(Part::EnvInit, w, none)
                  : player.all_hold(Part::SysTrans, here, w))
        out.push_back(std::move(w));
    return out;
  };
  auto least_move = [&](const Valuation& here, bool initial, Valuation& move, std::vector<Valuation>& answers) {
    bool found = false;
    for (Valuation& x : Player::assignments(here, player.inputs())) {
      if (!(initial ? player.all_hold(Part::EnvInit, x, none) : player.all_hold(Part::EnvTrans, here, x))) continue;
      if (!found) move = x;
      found = true;
      answers = answers_to(here, x, initial);
      if (!answers.empty()) {
        move = x;
        return true;
      }
    }
    return false;
  };
  Valuation move;
  std::vector<Valuation> answers;
  if (!least_move(none, true, move, answers)) {
    play.no_start = true;
    return play;
  }
  // The robot's best answer among `answers`, the environment having moved from `here`.
  auto best_answer = [&](const Valuation& here) {
    PlayStep s;
    s.goal = goal;
    s.valuation = answers[player.choose(goal, -2, here, answers)];
    s.options = player.options(answers);
    s.distance = player.distance(goal, s.valuation);
    return s;
  };
  PlayStep first = best_answer(none);
  play.steps.push_back(first);
  std::map<Valuation, std::size_t> seen{{first.valuation, 0}};
  for (std::size_t step = 0; step < max_steps; ++step) {
    const Valuation here = play.steps.back().valuation;
    if (!least_move(here, false, move, answers)) {
      play.dead_end = true;
      play.dead_end_move = move.empty() ? here : move;
      if (!move.empty()) play.dead_end_why = player.why_not_better(goal, here, move, nullptr);
      return play;
    }
    PlayStep next = best_answer(here);
    next.stands_still = player.same_place(here, next.valuation);
    next.why = player.why_not_better(goal, here, next.valuation, &next.valuation);
    play.steps.push_back(std::move(next));
    if (auto [at, fresh] = seen.emplace(play.steps.back().valuation, play.steps.size() - 1); !fresh) {
      play.loop_start = static_cast<int>(at->second);
      play.unmet_goals = player.unmet(play.steps, at->second);
      return play;
    }
  }
  play.truncated = true;
  return play;
}

}  // namespace mnemo::analysis
