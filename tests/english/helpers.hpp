// Shared by the english tests: a small task vocabulary, translation of English text, equivalence
// of formulas on MEANING (every assignment of the current and next state), and a sentence's
// translation compared part by part with the formulas it should give.
#pragma once

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "english/lexer.hpp"
#include "english/meaning.hpp"
#include "english/parser.hpp"

namespace mnemo::english::testing {

// sensors s, t; actions a, b; custom c; regions r, q; the stay atom.
inline Vocabulary small_vocabulary() {
  Vocabulary v;
  v.add("s", PropKind::Sensor);
  v.add("t", PropKind::Sensor);
  v.add("a", PropKind::Action);
  v.add("b", PropKind::Action);
  v.add("c", PropKind::Custom);
  v.add("r", PropKind::Region);
  v.add("q", PropKind::Region);
  v.add("stay_there", PropKind::Stay);
  return v;
}

inline std::vector<ltlmop::SpecLine> lines_of(const std::string& text) {
  std::vector<ltlmop::SpecLine> out;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) out.push_back({++n, line});
  return out;
}

inline Translation translate_text(const std::string& text, Grammar grammar, bool stay_there = true,
                                  Vocabulary v = small_vocabulary()) {
  auto sentences = parse_sentences(split_sentences(lines_of(text), "task.spec"), grammar);
  return translate(sentences, std::move(v), MeaningOptions{grammar, stay_there});
}

// The conjunction of everything a translation puts in one part (all sentences).
inline Formula part_of(const Translation& t, Part p) {
  std::vector<Formula> parts;
  for (const auto& s : t.sentences)
    for (const auto& r : s.requirements)
      if (r.part == p) parts.push_back(r.formula);
  return f_and(parts);
}

inline std::vector<Formula> list_of(const Translation& t, Part p) {
  std::vector<Formula> parts;
  for (const auto& s : t.sentences)
    for (const auto& r : s.requirements)
      if (r.part == p) parts.push_back(r.formula);
  return parts;
}

// Equal truth value on every assignment of the atoms either formula reads (now and next); n is the
// number of variables.
inline bool equivalent(const Formula& f, const Formula& g, int n) {
  std::vector<std::pair<int, bool>> atoms;
  auto collect = [&](int var, bool primed) {
    for (const auto& a : atoms)
      if (a.first == var && a.second == primed) return;
    atoms.emplace_back(var, primed);
  };
  for_each_atom(f, collect);
  for_each_atom(g, collect);
  std::vector<bool> now(static_cast<std::size_t>(n)), next(static_cast<std::size_t>(n));
  for (long bits = 0; bits < (1L << atoms.size()); ++bits) {
    for (std::size_t i = 0; i < atoms.size(); ++i)
      (atoms[i].second ? next : now)[static_cast<std::size_t>(atoms[i].first)] = (bits >> i) & 1;
    if (evaluate(f, now, next) != evaluate(g, now, next)) return false;
  }
  return true;
}

inline bool reads_var(const Formula& f, int var) {
  bool found = false;
  for_each_atom(f, [&](int v, bool) { found = found || v == var; });
  return found;
}

// Livenesses compared as sets of meanings (order free).
inline bool same_livenesses(const std::vector<Formula>& got, const std::vector<Formula>& want, int n) {
  if (got.size() != want.size()) return false;
  std::vector<bool> used(got.size(), false);
  for (const auto& w : want) {
    bool found = false;
    for (std::size_t i = 0; i < got.size() && !found; ++i)
      if (!used[i] && equivalent(got[i], w, n)) used[i] = found = true;
    if (!found) return false;
  }
  return true;
}

// What a sentence's translation must be, part by part: a row of Table I or a mission pattern.
struct ExpectedParts {
  Formula sys_trans = f_true();
  std::vector<Formula> sys_liveness;
  int memories = 0;
};

// The sentence, translated over `v` in the memory grammar, makes `e.memories` memory propositions
// (the variables after v's, in creation order), each false initially, the system safety and
// livenesses of `e` on meaning, and no environment part.
inline void expect_row(const std::string& sentence, const ExpectedParts& e, bool stay_there = false,
                       Vocabulary v = small_vocabulary()) {
  SCOPED_TRACE(sentence);
  const int first_memory = static_cast<int>(v.propositions().size());
  Translation tr = translate_text(sentence, Grammar::Memory, stay_there, std::move(v));
  int n = static_cast<int>(tr.vocabulary.propositions().size());
  ASSERT_EQ(static_cast<int>(tr.memories.size()), e.memories);
  std::vector<Formula> init;
  for (int k = 0; k < e.memories; ++k) init.push_back(f_not(f_atom(first_memory + k)));
  EXPECT_TRUE(equivalent(part_of(tr, Part::SysInit), f_and(init), n)) << "every memory starts false";
  EXPECT_TRUE(equivalent(part_of(tr, Part::SysTrans), e.sys_trans, n))
      << to_infix(part_of(tr, Part::SysTrans), tr.vocabulary.names());
  EXPECT_TRUE(same_livenesses(list_of(tr, Part::SysLiveness), e.sys_liveness, n));
  EXPECT_TRUE(list_of(tr, Part::EnvTrans).empty());
  EXPECT_TRUE(list_of(tr, Part::EnvLiveness).empty());
}

}  // namespace mnemo::english::testing
