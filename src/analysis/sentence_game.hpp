// The GR(1) game of a Problem with any subset of its sentences switched on, on one set of BDDs.
//
// Delta debugging asks "is it still unsynthesizable?" of many subsets of the sentences. Encoding
// each requirement once and conjoining the kept ones is far cheaper than encoding every sub-
// specification anew: a SymbolicGame is built once for the whole specification and its parts
// (public members) are replaced by the conjunctions of the kept requirements before each check.
// Owns the BuDDy manager: only one SentenceGame (or other BddManager) may be alive at a time.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include <bdd.h>

#include "analysis/problem.hpp"
#include "synth/bdd_manager.hpp"
#include "synth/symbolic_game.hpp"

namespace mnemo::analysis {

class SentenceGame {
 public:
  explicit SentenceGame(const Problem& problem);
  ~SentenceGame();
  SentenceGame(const SentenceGame&) = delete;
  SentenceGame& operator=(const SentenceGame&) = delete;

  // Keeps the background and the sentences s with keep[s]; all sentences by default.
  void select(const std::vector<bool>& keep);
  void select_all();

  const Problem& problem() const { return problem_; }
  SymbolicGame& game() { return *game_; }
  // Which requirement of spec[part] each liveness of game() is (-1: the implicit `true`).
  const std::vector<int>& sys_goal_requirements() const { return sys_goals_; }
  const std::vector<int>& env_goal_requirements() const { return env_goals_; }
  // Requirement q of spec[part], encoded (whether selected or not).
  const bdd& requirement(Part part, std::size_t q) const { return requirements_[static_cast<std::size_t>(part)][q]; }

 private:
  const Problem& problem_;
  BddManager manager_;  // first: destroyed after every bdd below
  std::unique_ptr<SymbolicGame> game_;
  std::array<std::vector<bdd>, 6> requirements_;  // per part, per requirement of problem.spec
  std::vector<int> sys_goals_, env_goals_;
};

}  // namespace mnemo::analysis
