#include "analysis/environment_game.hpp"

#include <algorithm>
#include <ostream>

#include "formula/formula.hpp"

namespace mnemo::analysis {

namespace {

// A rank the controller writes as a goal number, else -1.
int goal_of_rank(const std::string& rank, std::size_t goals) {
  if (rank.empty() || rank.find_first_not_of("0123456789") != std::string::npos || rank.size() > 6) return -1;
  const std::size_t j = std::stoul(rank);
  return j < goals ? static_cast<int>(j) : -1;
}

}  // namespace

EnvironmentGame::EnvironmentGame(const Problem& problem, Strategy& strategy, std::uint64_t seed)
    : p_(problem), strategy_(strategy), monitor_(problem.spec, strategy), rng_(seed) {
  const auto& columns = strategy.variables();
  for (const auto& v : p_.spec.variables)
    column_.push_back(static_cast<int>(std::find(columns.begin(), columns.end(), v.name) - columns.begin()));
  for (std::size_t k = 0; k < strategy.num_inputs(); ++k) {
    sensors_.push_back(columns[k]);
    sensor_columns_.push_back(static_cast<int>(k));
  }
}

std::vector<bool> EnvironmentGame::spec_valuation(int state) const {
  const std::vector<bool>& v = strategy_.valuation(state);
  std::vector<bool> out(column_.size());
  for (std::size_t k = 0; k < column_.size(); ++k) out[k] = v[static_cast<std::size_t>(column_[k])];
  return out;
}

bool EnvironmentGame::begin(std::ostream& out) {
  out << "You play the environment; the robot's controller (" << strategy_.kind() << ") answers.\n"
      << "Each step, name the sensors to be true (" << join_words(sensors_, "the task has none")
      << "; '-' or nothing for none), 'random' for any the assumptions allow, 'help' or 'quit'.\n"
      << "First the sensors at the start.\n";
  return true;
}

std::string EnvironmentGame::prompt() const {
  return state_ ? "step " + std::to_string(outcome_.valuations.size()) + " sensors> " : "start sensors> ";
}

void EnvironmentGame::help(std::ostream& out) const {
  out << "moves: the names of the sensors to be true, the others false (" << join_words(sensors_, "none")
      << "); '-' or an empty line: none; 'random': sensors drawn among those the assumptions allow; "
         "'quit' ends the play\n";
}

void EnvironmentGame::show(int from, int to, std::ostream& out) {
  const PlayWords words(p_);
  const std::vector<bool> v = spec_valuation(to);
  out << (from < 0 ? "start" : "step " + std::to_string(outcome_.valuations.size() - 1)) << ": the environment senses "
      << join_words(words.sensors_on(v), "nothing") << "\n  " << words.robot(v) << "\n";
  const auto& goals = p_.spec[Part::SysLiveness];
  // The goal the controller was working toward, when this step meets it (others may hold too, as
  // an implication with a false condition does: not news).
  if (const int g = from < 0 ? -1 : goal_of_rank(strategy_.rank(from), goals.size()); g >= 0) {
    const std::vector<int> met = monitor_.goals_satisfied(from, to);
    const bool reached = std::find(met.begin(), met.end(), g) != met.end();
    // The controller moves on to its next goal one step later: the goal is news once.
    if (reached && last_reached_ != g) out << "  goal reached: " << words.sentence(goals[static_cast<std::size_t>(g)]) << "\n";
    last_reached_ = reached ? g : -1;
  }
  if (const int g = goal_of_rank(strategy_.rank(to), goals.size()); g >= 0)
    out << "  working toward: " << words.sentence(goals[static_cast<std::size_t>(g)]) << "\n";
}

bool EnvironmentGame::accept(int from, int to, std::ostream& out) {
  state_ = to;
  outcome_.valuations.push_back(spec_valuation(to));
  outcome_.states.push_back(to);
  show(from, to, out);
  // A probe of its own, so that the seeded draws of 'random' do not depend on it.
  std::mt19937_64 probe(0);
  if (!strategy_.random_inputs(to, probe)) {
    out << "The assumptions allow no next sensors from here: the robot has forced the environment out of "
           "its assumptions, and the play ends.\n";
    outcome_.end = PlayOutcome::End::EnvironmentStuck;
    return false;
  }
  return true;
}

bool EnvironmentGame::move(const std::vector<std::string>& words, std::ostream& out) {
  std::vector<bool> inputs(strategy_.num_inputs(), false);
  const bool random = words.size() == 1 && words[0] == "random";
  if (random && state_) {
    auto drawn = strategy_.random_inputs(*state_, rng_);
    if (!drawn) return false;  // accept() has already ended the play here
    inputs = *drawn;
    inputs.resize(strategy_.num_inputs());
  } else if (!random) {
    for (const std::string& w : words) {
      auto at = std::find(sensors_.begin(), sensors_.end(), w);
      if (at == sensors_.end()) {
        std::string why = unknown_name("sensor", w, sensors_);
        if (p_.spec.find(w)) why = "'" + w + "' is the robot's, not a sensor: you play the environment";
        out << "refused: " << why << "; 'help' lists the moves\n";
        ++outcome_.refused;
        return true;
      }
      inputs[static_cast<std::size_t>(sensor_columns_[static_cast<std::size_t>(at - sensors_.begin())])] = true;
    }
  }
  if (!state_) {
    std::vector<std::pair<int, bool>> fixed;
    if (!random)
      for (std::size_t k = 0; k < inputs.size(); ++k) fixed.push_back({static_cast<int>(k), inputs[k]});
    auto start = strategy_.start(fixed, {});
    if (!start) {
      // The initial assumptions these sensors break, in the user's sentences.
      std::vector<bool> v(column_.size(), false);
      for (std::size_t k = 0; k < column_.size(); ++k)
        if (static_cast<std::size_t>(column_[k]) < inputs.size()) v[k] = inputs[static_cast<std::size_t>(column_[k])];
      const PlayWords pw(p_);
      std::vector<std::string> broken;
      for (const auto& r : p_.spec[Part::EnvInit])
        if (!CompiledFormula(r.formula)(v, v)) broken.push_back(pw.sentence(r, true));
      out << "refused: the controller has no start with these sensors"
          << (broken.empty() ? "" : "; they break the initial assumption " + join_words(broken)) << "\n";
      ++outcome_.refused;
      return true;
    }
    return accept(-1, *start, out);
  }
  const std::vector<int> moves = strategy_.moves(*state_, inputs);
  if (moves.empty()) {
    std::vector<BrokenAssumption> broken = strategy_.broken_assumptions(*state_, inputs);
    if (broken.empty()) broken = monitor_.broken_assumptions(*state_, inputs);
    std::vector<std::string> named;
    for (const BrokenAssumption& a : broken) {
      std::string text = a.requirement;  // the user's sentence where it is one (without its full stop)
      for (const UserSentence& u : p_.sentences)
        if (a.where.line > 0 && u.where.line == a.where.line && u.where.file == a.where.file) text = u.text;
      named.push_back((a.where.line > 0 ? a.where.file + ":" + std::to_string(a.where.line) + ": " : std::string()) + text);
    }
    out << "refused: these sensors break the assumption" << (named.size() > 1 ? "s " : " ")
        << join_words(named, "(not named by the controller)") << "; the robot stays as it was\n";
    ++outcome_.refused;
    return true;
  }
  return accept(*state_, moves.front(), out);
}

void EnvironmentGame::stop(std::ostream& out) {
  out << "The play stops after " << outcome_.valuations.size() - 1 << " steps (--max-steps).\n";
  outcome_.end = PlayOutcome::End::MaxSteps;
}

}  // namespace mnemo::analysis
