// Internal to the parser (layer 1): what the sentence forms of mission_parser.cpp need of the
// recursive-descent parser of parser.cpp, which implements it. Positions are token indices of the
// sentence; every failure is the parser's located InputError with its closest forms.
#pragma once

#include <cstddef>
#include <initializer_list>
#include <string>
#include <vector>

#include "english/ast.hpp"

namespace mnemo::english {

class ParseCursor {
 public:
  virtual ~ParseCursor() = default;
  virtual std::size_t position() const = 0;
  virtual std::size_t size() const = 0;
  virtual const Token& token(std::size_t i) const = 0;
  // The word k tokens ahead is w (lower case).
  virtual bool is(std::size_t k, const char* w) const = 0;
  virtual bool accept(const char* w) = 0;
  virtual bool accept_seq(std::initializer_list<const char*> ws) = 0;
  virtual bool accept_comma() = 0;
  virtual void advance() = 0;
  // One place: a name, a locative, `any G`/`all G`, `not ...` or a parenthesized formula (no bare
  // and/or, which join the places of a list).
  virtual ExprPtr place() = 0;
  virtual ExprPtr condition() = 0;
  virtual Requirement requirement() = 0;
  [[noreturn]] virtual void fail(const std::string& msg, std::vector<std::string> notes) = 0;
  virtual void need_memory(std::size_t at, const std::string& what) = 0;
};

// At the start of a sentence: when its words make a mission pattern (a list of places with
// `, then`, `in this order`, `in strict order`, a count `at most|at least|exactly N times`,
// `patrol ...`, `stay in A until ...`, `never ... before ...`), parses it into `out` and says so;
// otherwise leaves the cursor where it was and returns false.
bool parse_mission(ParseCursor& c, Sentence& out);

// After `after each time C, R`: `eventually`, `next` or `within N steps` make it a reaction pattern.
void parse_reaction_suffix(ParseCursor& c, Sentence& out);

}  // namespace mnemo::english
