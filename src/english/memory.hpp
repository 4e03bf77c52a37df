// Memory propositions (the paper's Definition 1) and the registry that shares them.
//
// Every memory of Table I has the one shape  G(X m <-> ((set | m) & !reset)), m false initially:
// type 1 sets on X phi_c and never resets, type 4 resets on X phi_2, type *4 on X phi_req, ...
// Two sentences that need the same (set, reset) share one proposition. Names follow the paper:
// `m_` and the propositions it remembers (`m_truck`, `m_order_kitchen`), unique and legal in
// every output format.
//
// Stay there (the paper's Section V, Problem 2): a memory whose setting reads a sensor gets
// G((!m & set & !reset) -> stay), so it is set in a motionless step that LTLMoP's executor commits at
// once (for "after each time you have sensed order": G((!m & X order) -> (X r <-> r))). A setting
// that reads a region (the robot's own arrival) gets none: the stay would forbid the arrival; a
// reset that reads a region is left out of the trigger, as in the paper's formula.
#pragma once

#include <string>
#include <vector>

#include "english/vocabulary.hpp"
#include "formula/formula.hpp"
#include "gr1/spec.hpp"

namespace mnemo::english {

struct MemoryProposition {
  std::string name;
  int var = -1;            // in the Vocabulary
  std::string remembers;   // in English, for --explain
  Formula set, reset;      // over the Vocabulary, primed where the memory reads the next state
  int sentence = -1;       // the first sentence that needed it
  bool stay = false;       // sensor-triggered: gets a stay-there condition
  // When set, the step that must be motionless instead of (!m & set & !reset): a counter's bit
  // turns true on counting too, and only the count's start is a sensor's.
  Formula stay_when;
};

struct MemoryRequirement {
  Part part;
  Formula formula;
};

class MemoryRegistry {
 public:
  // The memory with this setting and resetting, created (named after `stem`) if no sentence needed
  // it before. `created` tells whether it is new.
  const MemoryProposition& get(Vocabulary& vocabulary, const std::string& stem, const Formula& set,
                               const Formula& reset, const std::string& remembers, int sentence,
                               bool& created);

  // A memory whose update reads memories made after it, or itself (the bits of a counter, the
  // places of a round): named now, defined by define() once they all exist; never shared.
  int reserve(Vocabulary& vocabulary, const std::string& name, const std::string& remembers, int sentence);
  // `stay_when`: null for the usual trigger; a formula (false: none) for a stay of its own. A
  // reset that is f_not(set) itself makes the update m' <-> set.
  const MemoryProposition& define(int var, const Formula& set, const Formula& reset, const Vocabulary& vocabulary,
                                  const Formula& stay_when = nullptr);

  const std::vector<MemoryProposition>& memories() const { return memories_; }

  // What defines a memory: false initially, its update, and (when asked and sensor-triggered) its stay.
  static std::vector<MemoryRequirement> definition(const MemoryProposition& m, const Vocabulary& vocabulary,
                                                   bool stay_there);

 private:
  std::vector<MemoryProposition> memories_;
  std::vector<std::string> keys_;
};

}  // namespace mnemo::english
