#include "analysis/robot_game.hpp"

#include <algorithm>
#include <climits>
#include <ostream>
#include <tuple>

namespace mnemo::analysis {

namespace {

// Past this many free bits (region bits and memories) a refused move is not searched for its
// nearest version: it is refused without reasons.
constexpr std::size_t kMaxFreeBits = 14;

}  // namespace

RobotGame::RobotGame(const Problem& problem, std::uint64_t seed, std::size_t max_states)
    : p_(problem), game_(problem), words_(problem), rng_(seed) {
  game_.select_all();
  cs_ = extract_counterstrategy(game_, max_states);
  const Controller& a = cs_.automaton;
  for (const auto& v : p_.spec.variables) column_.push_back(a.column(v.name) ? *a.column(v.name) : -1);
  regions_ = p_.regions;
  for (int k : words_.actions()) actions_.push_back(p_.spec.variables[static_cast<std::size_t>(k)].name);
}

std::vector<bool> RobotGame::valuation(int state) const {
  std::vector<bool> v(column_.size(), false);
  const auto& row = cs_.automaton.states[static_cast<std::size_t>(state)].valuation;
  for (std::size_t k = 0; k < column_.size(); ++k)
    if (column_[k] >= 0) v[k] = row[static_cast<std::size_t>(column_[k])];
  return v;
}

std::string RobotGame::goal_words(int state) const {
  const int g = blocked_goal(game_, cs_.automaton.states[static_cast<std::size_t>(state)].rank, -1);
  if (g < 0) return "all its goals";
  std::string quoted = "'";  // appended piece by piece: GCC 12 misreads "'" + s as overlapping copies
  quoted += words_.sentence(p_.spec[Part::SysLiveness][static_cast<std::size_t>(g)]);
  quoted += "'";
  return quoted;
}

bool RobotGame::begin(std::ostream& out) {
  const Controller& a = cs_.automaton;
  out << "The task is unrealizable: you play the robot against the environment's counterstrategy ("
      << a.states.size() << " states" << (cs_.truncated ? ", cut short" : "") << ").\n"
      << "Each step, name " << (words_.has_regions() ? "the region to go to (or 'stay') and the actions to be on"
                                                     : "the outputs to be true")
      << " ('-' or nothing for none); 'random' for any allowed move, 'help' or 'quit'.\n";
  if (a.initial.empty()) {
    out << "The robot has no start: the initial conditions leave it none for the environment's start.\n";
    outcome_.end = PlayOutcome::End::NoStart;
    return false;
  }
  out << "The environment will keep the robot from " << goal_words(a.initial.front()) << ".\n";
  if (a.initial.size() == 1) return accept(a.initial.front(), out);
  choices_ = a.initial;
  env_move_ = valuation(a.initial.front());
  out << "start: the environment senses " << join_words(words_.sensors_on(env_move_), "nothing")
      << "; choose the robot's start\n";
  return true;
}

std::string RobotGame::prompt() const {
  return state_ < 0 ? "start robot> " : "step " + std::to_string(outcome_.valuations.size()) + " robot> ";
}

void RobotGame::help(std::ostream& out) const {
  if (words_.has_regions())
    out << "moves: a region (" << join_words(regions_) << ") or 'stay', then the actions to be on ("
        << join_words(actions_) << "), the others off; the memory propositions follow by themselves\n";
  else
    out << "moves: the outputs to be true (" << join_words(actions_) << "), the others false\n";
  out << "'random': one of the moves the robot's safety allows; 'quit' ends the play\n";
}

bool RobotGame::parse(const std::vector<std::string>& words, std::string& region, std::vector<int>& actions,
                      std::ostream& out) {
  auto refuse = [&](const std::string& why) {
    out << "refused: " << why << "; 'help' lists the moves\n";
    ++outcome_.refused;
    return false;
  };
  for (const std::string& w : words) {
    if (words_.has_regions() && (w == "stay" || std::find(regions_.begin(), regions_.end(), w) != regions_.end())) {
      const std::string r = w == "stay" ? (state_ >= 0 ? p_.region_of(valuation(state_)) : "") : w;
      if (w == "stay" && state_ < 0) return refuse("the robot has no place to stay in yet: name its start region");
      if (!region.empty() && region != r) return refuse("one region a move ('" + region + "' and '" + w + "')");
      region = r;
      continue;
    }
    if (auto at = std::find(actions_.begin(), actions_.end(), w); at != actions_.end()) {
      actions.push_back(words_.actions()[static_cast<std::size_t>(at - actions_.begin())]);
      continue;
    }
    if (auto var = p_.spec.find(w)) {
      if (words_.is_memory(*var)) return refuse("'" + w + "' is a memory proposition: it follows the robot's moves by itself");
      if (p_.spec.variables[static_cast<std::size_t>(*var)].owner == Owner::Env)
        return refuse("'" + w + "' is a sensor: the environment chooses it");
    }
    std::vector<std::string> known = regions_;
    if (words_.has_regions()) known.push_back("stay");
    known.insert(known.end(), actions_.begin(), actions_.end());
    return refuse(unknown_name(words_.has_regions() ? "region or action" : "output", w, known));
  }
  if (region.empty() && words_.has_regions()) {
    if (state_ < 0) return refuse("name the robot's start region");
    region = p_.region_of(valuation(state_));
  }
  return true;
}

std::vector<bool> RobotGame::nearest_version(const std::vector<bool>& here, const std::vector<bool>& env_move,
                                             const std::string& region, const std::vector<int>& actions, Refusal& why) {
  std::vector<bool> base = env_move;
  for (int k : words_.actions())
    base[static_cast<std::size_t>(k)] = std::find(actions.begin(), actions.end(), k) != actions.end();
  std::vector<int> free = p_.region_bits;
  for (const auto& m : p_.memories) free.push_back(m.var);
  if (free.size() > kMaxFreeBits) free.clear();
  std::vector<bool> best = base;
  std::tuple<bool, std::size_t> best_key{true, SIZE_MAX};
  for (unsigned long m = 0; m < (1UL << free.size()); ++m) {
    std::vector<bool> w = base;
    for (std::size_t b = 0; b < free.size(); ++b) w[static_cast<std::size_t>(free[b])] = (m >> b) & 1;
    if (words_.has_regions() && p_.region_of(w) != region) continue;
    Refusal r = refusal(game_, here, w);
    const std::tuple<bool, std::size_t> key{r.background, r.why.size()};
    if (key < best_key) {
      best_key = key;
      best = w;
      why = std::move(r);
    }
  }
  return best;
}

bool RobotGame::move(const std::vector<std::string>& words, std::ostream& out) {
  if (words.size() == 1 && words[0] == "random") {
    std::uniform_int_distribution<std::size_t> pick(0, choices_.size() - 1);
    return accept(choices_[pick(rng_)], out);
  }
  std::string region;
  std::vector<int> actions;
  if (!parse(words, region, actions, out)) return true;
  for (int s : choices_) {
    const std::vector<bool> v = valuation(s);
    if (words_.has_regions() && p_.region_of(v) != region) continue;
    if (std::all_of(words_.actions().begin(), words_.actions().end(), [&](int k) {
          return v[static_cast<std::size_t>(k)] == (std::find(actions.begin(), actions.end(), k) != actions.end());
        }))
      return accept(s, out);
  }
  ++outcome_.refused;
  if (state_ < 0) {
    std::vector<std::string> places;
    for (int s : choices_) places.push_back(words_.robot(valuation(s)).substr(std::string("the robot is ").size()));
    out << "refused: the initial conditions allow only these starts: " << join_words(places) << "\n";
    return true;
  }
  const std::vector<bool> here = valuation(state_);
  Refusal why;
  const std::vector<bool> w = nearest_version(here, env_move_, region, actions, why);
  std::vector<std::string> reasons;
  for (const Citation& c : why.why) reasons.push_back(c.words);
  if (!reasons.empty()) {
    std::string joined;
    for (const auto& r : reasons) joined += (joined.empty() ? "" : "; ") + r;
    out << "refused: " << joined << "\n";
  } else if (why.background) {
    out << "refused: the robot cannot get from " << p_.region_of(here) << " to " << region
        << " in one step (the map allows only moves to adjacent regions)\n";
  } else {
    out << "refused: no move of the robot is " << words_.robot(w).substr(std::string("the robot is ").size()) << "\n";
  }
  return true;
}

bool RobotGame::accept(int state, std::ostream& out) {
  const Controller& a = cs_.automaton;
  state_ = state;
  const std::vector<bool> v = valuation(state);
  const bool start = outcome_.valuations.empty();
  outcome_.valuations.push_back(v);
  outcome_.states.push_back(state);
  out << (start ? "start" : "step " + std::to_string(outcome_.valuations.size() - 1)) << ": the environment senses "
      << join_words(words_.sensors_on(v), "nothing") << "\n  " << words_.robot(v) << "\n";
  outcome_.goal = blocked_goal(game_, a.states[static_cast<std::size_t>(state)].rank, -1);
  if (auto [at, fresh] = seen_.emplace(state, outcome_.valuations.size() - 1); !fresh) {
    outcome_.loop_start = static_cast<int>(at->second);
    outcome_.end = PlayOutcome::End::Loop;
    out << "The play is back where it was at " << (at->second == 0 ? std::string("the start") : "step " + std::to_string(at->second))
        << ": the environment answers the same way from the same state, so it can repeat this loop for ever, keeping "
           "its assumptions, and whatever the robot does it never achieves "
        << goal_words(state) << ".\n";
    return false;
  }
  return show_next(out);
}

bool RobotGame::show_next(std::ostream& out) {
  const Controller& a = cs_.automaton;
  const std::vector<bool> here = valuation(state_);
  const auto& succ = a.states[static_cast<std::size_t>(state_)].successors;
  if (succ.empty()) {
    auto dead = cs_.dead_end_moves.find(state_);
    if (dead == cs_.dead_end_moves.end()) {
      out << "The counterstrategy was cut short at " << a.states.size() << " states: the play cannot go on from here.\n";
      outcome_.end = PlayOutcome::End::MaxSteps;
      return false;
    }
    std::vector<bool> move = here;
    for (int k : p_.spec.inputs()) move[static_cast<std::size_t>(k)] = dead->second[static_cast<std::size_t>(k)];
    out << "The environment now senses " << join_words(words_.sensors_on(move), "nothing")
        << ", and the robot has no move that keeps its safety: it has lost.\n";
    outcome_.end = PlayOutcome::End::DeadEnd;
    return false;
  }
  choices_ = succ;
  env_move_ = here;
  const std::vector<bool> next = valuation(succ.front());
  for (int k : p_.spec.inputs()) env_move_[static_cast<std::size_t>(k)] = next[static_cast<std::size_t>(k)];
  out << "  the environment now senses " << join_words(words_.sensors_on(env_move_), "nothing") << "; your move\n";
  return true;
}

void RobotGame::stop(std::ostream& out) {
  out << "The play stops after " << outcome_.valuations.size() - 1 << " steps (--max-steps); the environment keeps "
      << "the robot from " << (state_ >= 0 ? goal_words(state_) : std::string("its goals")) << ".\n";
  outcome_.end = PlayOutcome::End::MaxSteps;
}

}  // namespace mnemo::analysis
