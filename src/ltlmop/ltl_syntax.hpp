// LTLMoP's LTL as written, one grammar for both places it is read: the `.ltl` of the JTLV pair
// (ltlmop/jtlv.hpp) and the Spec section of a `parser: ltl` task (english/ltl_spec.hpp).
//
// JTLV's syntax as LTLMoP writes it:  [] <> next(...) ! & | -> <-> TRUE FALSE ( )  and names
// (`e.x`, `s.x`, or bare). Precedence as JTLV's: <-> lowest, then -> (right associative), |, &,
// then the unary operators (!, [], <>, next). The tree keeps every operator (temporal ones too,
// wherever they stand) and where its token is, so that each reader decides what its input may say
// (which conjuncts are GR(1), what a name means) and says it at the right column. Syntax errors are
// located InputErrors; nesting deeper than kMaxLtlDepth is refused rather than risking the stack.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "diag/diagnostic.hpp"

namespace mnemo::ltlmop {

constexpr int kMaxLtlDepth = 300;

struct LtlNode {
  enum Kind { Atom, True, False, Not, And, Or, Implies, Iff, Next, Always, Eventually } kind = Atom;
  std::string name;           // Atom: as written ("e.truck", "kitchen")
  std::size_t offset = 0;     // of the token that made it, in the text given to the parser
  std::size_t length = 1;
  bool grouped = false;       // written in parentheses of its own: `(a & b)`
  std::vector<LtlNode> kids;
};

struct LtlToken {
  std::string text;  // an operator, a word, or "" at the end
  std::size_t offset = 0;
  std::size_t length = 1;
};

// What a reader's messages say of its input, and the two tokens only JTLV's files have.
struct LtlDialect {
  bool dash_comments = false;
  bool semicolons = false;      // `;` a token (it ends JTLV's LTLSPEC), else an unexpected character
  std::string characters_note;  // after "unexpected character"
  std::string operand_note;     // after "unexpected end of the formula" / "unexpected '...'"
};

class LtlParser {
 public:
  // `locate(offset, length)`: the place of a stretch of `text`, for the errors.
  LtlParser(std::string text, std::function<SourceLocation(std::size_t, std::size_t)> locate, LtlDialect dialect);

  // One formula, from the current token on.
  LtlNode formula();
  const LtlToken& peek() const { return tokens_[pos_]; }
  void expect(const std::string& what);
  void skip() { ++pos_; }
  [[noreturn]] void fail(std::size_t offset, std::size_t length, const std::string& message,
                         std::vector<std::string> notes = {}) const;
  [[noreturn]] void fail(const LtlToken& t, const std::string& message, std::vector<std::string> notes = {}) const {
    fail(t.offset, t.length, message, std::move(notes));
  }
  const std::string& text() const { return text_; }

 private:
  void tokenize();
  void check_depth(int depth) const;
  LtlNode iff(int depth);
  LtlNode implies(int depth);
  LtlNode disjunction(int depth);
  LtlNode conjunction(int depth);
  LtlNode unary(int depth);

  std::string text_;
  std::function<SourceLocation(std::size_t, std::size_t)> locate_;
  LtlDialect dialect_;
  std::vector<LtlToken> tokens_;
  std::size_t pos_ = 0;
};

// Where `n` starts in the text: its leftmost token (the first operand's, for a binary operator).
std::size_t ltl_start(const LtlNode& n);

// The conjuncts of `n` in order: its And nodes taken apart, those for which `whole` says true kept
// as one conjunct.
void flatten_and(const LtlNode& n, std::vector<const LtlNode*>& out,
                 const std::function<bool(const LtlNode&)>& whole = nullptr);

}  // namespace mnemo::ltlmop
