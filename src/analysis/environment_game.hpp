// `mnemo play` on a realizable task: the user is the environment, the controller answers.
//
// Each step shows the robot's state in the user's words (its region, the actions on, the memory
// propositions on with what they remember, the goal the controller works toward, as its sentence)
// and asks for the next sensors: the names of those to be true. The controller is driven through
// the one Strategy interface (automaton/strategy.hpp), explicit or symbolic, taking the first of its
// moves as `mnemo execute` does; sensors no move accepts are refused, naming the assumption
// sentences they break (the strategy's own, else exec/monitor.hpp's RuntimeMonitor). `random`
// draws the sensors uniformly among those the assumptions allow (Strategy::random_inputs, seeded).
#pragma once

#include <cstdint>
#include <optional>
#include <random>

#include "analysis/play_session.hpp"
#include "analysis/problem.hpp"
#include "automaton/strategy.hpp"
#include "exec/monitor.hpp"

namespace mnemo::analysis {

class EnvironmentGame : public Game {
 public:
  // The strategy must implement problem.spec (columns matched by name); both must outlive the game.
  EnvironmentGame(const Problem& problem, Strategy& strategy, std::uint64_t seed);

  bool begin(std::ostream& out) override;
  std::string prompt() const override;
  bool move(const std::vector<std::string>& words, std::ostream& out) override;
  void help(std::ostream& out) const override;
  void stop(std::ostream& out) override;

 private:
  std::vector<bool> spec_valuation(int state) const;
  void show(int from, int to, std::ostream& out);
  bool accept(int from, int to, std::ostream& out);

  const Problem& p_;
  Strategy& strategy_;
  RuntimeMonitor monitor_;
  std::mt19937_64 rng_;
  std::vector<int> column_;                 // spec variable -> strategy column
  std::vector<std::string> sensors_;        // spec inputs' names, in column order of the strategy
  std::vector<int> sensor_columns_;
  std::optional<int> state_;
  int last_reached_ = -1;  // the goal the last step reported reached
};

}  // namespace mnemo::analysis
