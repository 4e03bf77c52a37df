// Recursive-descent parser for both structured-English grammars (layer 1: text -> Sentence trees).
//
// Grammar 1 is LTLMoP's structured English; grammar 2 adds the paper's Table I forms ("once ... from
// now on", "after each time ...", "only once ...", "until", "while", "eventually ... only once",
// perfect tense). A grammar-2 form in a grammar-1 file is an error that says which option enables it.
// Conditions follow LTLMoP's reading: a tense phrase ("you are not activating a and b") covers the
// words up to the next tense phrase, so this one means !(a & b); and/or/not otherwise have the
// usual precedence (not, then and, then or) and parentheses group. Wherever a region may stand, so
// may LTLMoP's locatives (`near r`, `within 40 of r` / `from r`, `between a and b`, also after `the
// region`): one Locative node, the `and` of `between` being part of the phrase.
// Errors are InputErrors at the offending word with the sentence forms that come closest.
#pragma once

#include <vector>

#include "english/ast.hpp"

namespace mnemo::english {

Sentence parse_sentence(const SentenceSource& source, Grammar grammar, int index);
std::vector<Sentence> parse_sentences(const std::vector<SentenceSource>& sources, Grammar grammar);

}  // namespace mnemo::english
