// `mnemo play` on an unrealizable task: the user is the robot against the environment's
// counterstrategy (counterstrategy.hpp), as in LTLMoP's Mopsy (Raman and Kress-Gazit, "Explaining
// impossible high-level robot behaviors", IEEE T-RO 2013).
//
// Each step shows the sensors the counterstrategy chose and asks for the robot's move: a region
// (or `stay`) and the actions to be on (for .slugsin, the outputs to be true); the memory
// propositions follow by themselves. A move is accepted when it is one of the counterstrategy's
// successors (they are every answer the system's safety allows); otherwise it is refused naming
// the sentences that forbid it, found as the told play finds them (best_play.hpp's refusal). The
// counterstrategy's choice is a function of its state, so when a state comes back the environment
// can repeat the loop for ever: the play stops there, naming the goal the environment blocks (the
// rank's j), and likewise at a dead end (the robot has no move that keeps its safety). `random`
// takes one of the allowed moves, seeded.
#pragma once

#include <cstdint>
#include <map>
#include <random>

#include "analysis/best_play.hpp"
#include "analysis/counterstrategy.hpp"
#include "analysis/play_session.hpp"
#include "analysis/problem.hpp"
#include "analysis/sentence_game.hpp"

namespace mnemo::analysis {

class RobotGame : public Game {
 public:
  // Precondition: problem is unrealizable (system side). Builds the BDDs (one BddManager alive at
  // a time: no other may exist while the game lives) and the counterstrategy.
  RobotGame(const Problem& problem, std::uint64_t seed, std::size_t max_states = 20000);

  bool begin(std::ostream& out) override;
  std::string prompt() const override;
  bool move(const std::vector<std::string>& words, std::ostream& out) override;
  void help(std::ostream& out) const override;
  void stop(std::ostream& out) override;

  const Counterstrategy& counterstrategy() const { return cs_; }

 private:
  std::vector<bool> valuation(int state) const;
  // The move's region (the robot's own for none or `stay`) and actions; false when refused (said).
  bool parse(const std::vector<std::string>& words, std::string& region, std::vector<int>& actions, std::ostream& out);
  // The nearest version of a refused move: the region bits and memories that break the fewest of
  // the user's sentences (the background kept where it can be), and its reasons.
  std::vector<bool> nearest_version(const std::vector<bool>& here, const std::vector<bool>& env_move,
                                    const std::string& region, const std::vector<int>& actions, Refusal& why);
  bool accept(int state, std::ostream& out);
  bool show_next(std::ostream& out);
  std::string goal_words(int state) const;

  const Problem& p_;
  mutable SentenceGame game_;  // blocked_goal and refusal read its BDDs
  Counterstrategy cs_;
  PlayWords words_;
  std::mt19937_64 rng_;
  std::vector<int> column_;  // spec variable -> counterstrategy column (-1: none)
  std::vector<std::string> regions_, actions_;
  std::vector<int> choices_;  // the states the robot may move to now
  std::vector<bool> env_move_;  // the environment's next sensors (spec order)
  std::map<int, std::size_t> seen_;
  int state_ = -1;
};

}  // namespace mnemo::analysis
