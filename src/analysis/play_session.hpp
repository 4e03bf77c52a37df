// `mnemo play`: a task played in the terminal, one move a line (issue #19), as LTLMoP's Mopsy lets
// the user play the robot against the environment's counterstrategy and Spectra's walker lets the
// user play either side.
//
// A game is line-oriented so that it works in a pipe, in tmux and from a script: each prompt is one
// line's start, flushed; each move is one line; no terminal control codes. `quit` or the end of the
// input ends it cleanly, and max_steps accepted moves end a script that never does. The two games
// (environment_game.hpp: the user is the environment against a controller; robot_game.hpp: the user
// is the robot against the counterstrategy) share this loop; a refused move changes nothing.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

#include "analysis/problem.hpp"

namespace mnemo::analysis {

// How a play ended, and what was played, for the face's exit code and for tests.
struct PlayOutcome {
  enum class End {
    EndOfInput,        // the input ended (or `quit`)
    MaxSteps,          // max_steps moves accepted
    Loop,              // robot game: the play came back to a state of the counterstrategy
    DeadEnd,           // robot game: the robot has no move that keeps its safety
    NoStart,           // no start: the robot (or the controller) has none for the user's side
    EnvironmentStuck,  // environment game: the assumptions allow no next sensors
  };
  End end = End::EndOfInput;
  bool quit = false;  // EndOfInput because of `quit`
  // The accepted steps, steps[0] the start: valuations in spec variable order, and the state of the
  // automaton played against (the controller's, or the counterstrategy's).
  std::vector<std::vector<bool>> valuations;
  std::vector<int> states;
  int loop_start = -1;     // Loop: the last step is steps[loop_start] again
  int goal = -1;           // robot game: the goal the environment blocks (spec[SysLiveness] index)
  std::size_t refused = 0;  // moves refused (unknown names, broken assumptions or sentences)
};

class Game {
 public:
  virtual ~Game() = default;
  // Says who plays what, and the state the first move answers; false when the game is already over.
  virtual bool begin(std::ostream& out) = 0;
  virtual std::string prompt() const = 0;
  // One move, the line's words (`-` removed); false when the game is over.
  virtual bool move(const std::vector<std::string>& words, std::ostream& out) = 0;
  virtual void help(std::ostream& out) const = 0;
  // max_steps moves were accepted: say where the play stands.
  virtual void stop(std::ostream& out) = 0;
  const PlayOutcome& outcome() const { return outcome_; }
  void quit() { outcome_.quit = true; }

 protected:
  PlayOutcome outcome_;
};

struct SessionOptions {
  std::size_t max_steps = 200;
  bool echo = false;  // write each move read after its prompt (input from a script or a pipe)
};

// Runs the game on the lines of `in`; every loop stops at the end of `in`.
PlayOutcome play_session(Game& game, std::istream& in, std::ostream& out, const SessionOptions& options);

// A valuation (spec variable order) in the user's words: the sensors on, the robot's place (its
// region; none for .slugsin), the actions on (outputs neither region bits nor memories; for
// .slugsin every output), the memory propositions on with what they remember.
class PlayWords {
 public:
  explicit PlayWords(const Problem& problem);
  bool has_regions() const { return !p_.regions.empty(); }
  std::vector<std::string> sensors_on(const std::vector<bool>& v) const;
  std::vector<std::string> actions_on(const std::vector<bool>& v) const;
  std::vector<std::string> memories_on(const std::vector<bool>& v) const;  // "m_x (the robot has ...)"
  std::string region(const std::vector<bool>& v) const;  // "" without regions
  // "the robot is in hall; actions on: beep; memory on: none"
  std::string robot(const std::vector<bool>& v) const;
  // "line 30: Visit lab", for a requirement of the user's (file:line: text when `located`).
  std::string sentence(const Requirement& r, bool located = false) const;
  const std::vector<int>& actions() const { return actions_; }  // variable indices
  bool is_memory(int var) const;

 private:
  const Problem& p_;
  std::vector<int> actions_;
};

// A move line's words: split at blanks and commas; `-` alone means none.
std::vector<std::string> move_words(const std::string& line);

// "a, b and c"; `none` when empty.
std::string join_words(const std::vector<std::string>& items, const std::string& none = "none");

// "unknown sensor 'trck' (did you mean 'truck'?)", through diag's closest_name.
std::string unknown_name(const std::string& kind, const std::string& name, const std::vector<std::string>& known);

}  // namespace mnemo::analysis
