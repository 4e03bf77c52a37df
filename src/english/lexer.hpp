// Sentences of a .spec file's Spec: text, cut into tokens that remember their columns.
//
// A sentence ends at a period (not one inside a word) or at the end of its line, as in LTLMoP (one
// sentence a line) and in the paper's Listing 2 (sentences ended by periods). `#` starts a comment
// that runs to the end of the line. Words are letters, digits, `_` and an apostrophe inside a word
// (`don't`); commas and parentheses are tokens of their own; a minus sign only right after `within`
// (so that `within -3 of r` is told that a distance cannot be negative). Anything else is a located
// InputError.
#pragma once

#include <string>
#include <vector>

#include "diag/diagnostic.hpp"
#include "ltlmop/spec_file.hpp"

namespace mnemo::english {

enum class TokenKind { Word, Comma, LParen, RParen };

struct Token {
  TokenKind kind = TokenKind::Word;
  std::string text;  // as written
  std::string word;  // lower case, for keywords
  int column = 1;    // 1-based column in the line
  int length = 1;
};

struct SentenceSource {
  std::string file;
  int line = 0;
  std::string line_text;  // the whole source line, for carets
  int column = 1;         // where the sentence starts
  int end_column = 1;     // one past its last character
  std::string text;       // the sentence itself
  std::vector<Token> tokens;

  SourceLocation where() const;                      // the whole sentence
  SourceLocation at(const Token& t) const;           // one token
  SourceLocation span(int column, int length) const; // any piece of the line
  SourceLocation after_end() const;                  // just past the sentence
};

std::vector<SentenceSource> split_sentences(const std::vector<ltlmop::SpecLine>& lines,
                                            const std::string& file);

}  // namespace mnemo::english
