// The meaning of the sentences (layer 2 of 3): Sentence trees -> GR(1) requirements over the task's
// propositions (regions as propositions, "stay there" as one atom), creating memory propositions.
//
// Grammar 1 follows LTLMoP's parseEnglishToLTL: a safety G(X phi) with every proposition primed; a
// goal GF(phi) with nothing primed; in a condition the present tense ("you are sensing s") is read in
// the next state, the past tense ("you sensed", "you were in") and bare propositions now, and inside
// a liveness nothing is primed; a safety over sensors only is an environment assumption, and then
// robot propositions in its condition are read now (the environment cannot see the robot's next
// move); `p is set on C and reset on R` is G(X p <-> ((C | p) & !R)) with C's and R's sensors read
// next and the robot's propositions now (LTLMoP's parseEvent).
// Grammar 2 adds Table I of Raman, Xu and Kress-Gazit, "Avoiding Forgetfulness" (IROS 2012): see
// table1.cpp for each row. A sentence's requirements include the definitions of the memories it is
// the first to need.
#pragma once

#include <vector>

#include "english/ast.hpp"
#include "english/memory.hpp"
#include "english/vocabulary.hpp"
#include "gr1/spec.hpp"

namespace mnemo::english {

struct TaskRequirement {
  Part part;
  Formula formula;  // over the Vocabulary
};

struct TranslatedSentence {
  std::vector<TaskRequirement> requirements;
};

struct Translation {
  Vocabulary vocabulary;
  std::vector<TranslatedSentence> sentences;  // one per input sentence, same order
  std::vector<MemoryProposition> memories;
};

struct MeaningOptions {
  Grammar grammar = Grammar::Structured;
  bool stay_there = true;  // add the stay-there conditions of sensor-triggered memories
};

// `vocabulary` holds the declared propositions and the regions (and the stay atom); groups and
// memory propositions are added while translating. Throws InputError at the offending words.
Translation translate(const std::vector<Sentence>& sentences, Vocabulary vocabulary, const MeaningOptions& options);

}  // namespace mnemo::english
