// Internal to the meaning layer: the translator shared by meaning.cpp (grammar 1) and table1.cpp
// (Table I's memory forms).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "english/meaning.hpp"

namespace mnemo::english {

// How the words of an expression are read.
enum class Mode {
  Requirement,  // the requirement of a safety (next) or liveness (now)
  Condition,    // tense decides: present = next (unless inside a liveness), past and bare = now
  Event,        // set/reset/toggle events: sensors next, robot propositions now
  Memory,       // Table I's phi: a state formula, the table's formulas place the X
  Init,         // initial conditions: now
};

struct Reading {
  Mode mode = Mode::Requirement;
  bool next = false;          // Requirement: read in the next state; Condition: present tense primes
  bool env = false;           // an environment requirement: robot propositions are never primed
  bool robot_only = false;    // sensors may not stand here
  bool sensors_only = false;  // robot propositions may not stand here
  bool regions_only = false;
  bool no_regions = false;
  const char* what = "";      // how the place is named in errors ("an initial region", ...)
};

struct Member {
  Formula formula;
  std::string text;  // its words in the sentence
};

class Translator {
 public:
  Translator(Vocabulary vocabulary, const MeaningOptions& options) : v_(std::move(vocabulary)), options_(options) {}
  Translation run(const std::vector<Sentence>& sentences);

  // grammar 1
  void base(const Sentence& s);
  // grammar 2: the forms of Table I (table1.cpp)
  void memory_form(const Sentence& s);
  void at_least_once(const Sentence& s, bool only_once);
  // the mission patterns of Menghi et al. (mission_patterns.cpp)
  void mission(const Sentence& s);

  Formula read(const Sentence& s, const Expr& e, const Reading& r, bool prime = false);
  std::vector<Member> members(const Sentence& s, const Expr& e, const Reading& r);
  Formula next(const Sentence& s, const Expr& where, const Formula& f);
  std::string text(const Sentence& s, int column, int length) const;
  std::string text(const Sentence& s, const Expr& e) const { return text(s, e.column, e.length); }
  [[noreturn]] void fail(const Sentence& s, int column, int length, const std::string& message,
                         std::vector<std::string> notes = {}) const;

  void push(Part part, Formula f) { out_->requirements.push_back({part, std::move(f)}); }
  Part safety_part(const Formula& f) const;
  Part liveness_part(const Formula& f) const;
  int memory(const Sentence& s, const std::vector<Formula>& named_after, const Formula& set, const Formula& reset,
             const std::string& remembers);

  Vocabulary v_;
  MeaningOptions options_;
  MemoryRegistry registry_;
  TranslatedSentence* out_ = nullptr;

 private:
  int resolve(const Sentence& s, const Expr& e, const Reading& r);
  const Group& group(const Sentence& s, const Expr& e);
  void define_group(const Sentence& s);
  void initial(const Sentence& s);
  void event(const Sentence& s);
  void conditional(const Sentence& s);
};

}  // namespace mnemo::english
