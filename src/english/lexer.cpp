#include "english/lexer.hpp"

#include <cctype>

namespace mnemo::english {

SourceLocation SentenceSource::where() const {
  return {file, line, column, std::max(1, end_column - column), line_text};
}
SourceLocation SentenceSource::at(const Token& t) const { return {file, line, t.column, t.length, line_text}; }
SourceLocation SentenceSource::span(int col, int length) const {
  return {file, line, col, std::max(1, length), line_text};
}
SourceLocation SentenceSource::after_end() const { return {file, line, end_column, 1, line_text}; }

namespace {

bool word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; }

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

void finish(std::vector<SentenceSource>& out, SentenceSource& s) {
  if (!s.tokens.empty()) {
    const Token& last = s.tokens.back();
    s.end_column = last.column + last.length;
    s.text = s.line_text.substr(static_cast<std::size_t>(s.column - 1),
                                static_cast<std::size_t>(s.end_column - s.column));
    out.push_back(std::move(s));
  }
  s = SentenceSource{};
}

}  // namespace

std::vector<SentenceSource> split_sentences(const std::vector<ltlmop::SpecLine>& lines,
                                            const std::string& file) {
  std::vector<SentenceSource> out;
  for (const auto& l : lines) {
    const std::string& t = l.text;
    SentenceSource s;
    auto start = [&](int col) {
      if (s.tokens.empty()) {
        s.file = file;
        s.line = l.line;
        s.line_text = t;
        s.column = col;
      }
    };
    std::size_t i = 0;
    while (i < t.size()) {
      char c = t[i];
      int col = static_cast<int>(i) + 1;
      if (c == '#') break;
      if (std::isspace(static_cast<unsigned char>(c)) != 0) {
        ++i;
        continue;
      }
      // A minus sign only in "within -3 of r": read as part of the distance, so that the parser can
      // say that a distance cannot be negative.
      bool negative_distance = c == '-' && i + 1 < t.size() && std::isdigit(static_cast<unsigned char>(t[i + 1])) != 0 &&
                               !s.tokens.empty() && s.tokens.back().word == "within";
      if (word_char(c) || negative_distance) {
        std::size_t j = negative_distance ? i + 1 : i;
        // Periods and apostrophes inside a word belong to it ("don't", "e.g"): LTLMoP keeps them too.
        while (j < t.size() &&
               (word_char(t[j]) || ((t[j] == '.' || t[j] == '\'') && j + 1 < t.size() && word_char(t[j + 1]) &&
                                    word_char(t[j - 1]))))
          ++j;
        start(col);
        std::string w = t.substr(i, j - i);
        s.tokens.push_back({TokenKind::Word, w, lower(w), col, static_cast<int>(j - i)});
        i = j;
        continue;
      }
      if (c == '.') {
        finish(out, s);
        ++i;
        continue;
      }
      TokenKind kind;
      if (c == ',') kind = TokenKind::Comma;
      else if (c == '(') kind = TokenKind::LParen;
      else if (c == ')') kind = TokenKind::RParen;
      else
        throw InputError(SourceLocation{file, l.line, col, 1, t},
                         std::string("unexpected character '") + c + "' in a sentence",
                         {"sentences are made of words, commas and parentheses; write 'and', 'or', 'not' "
                          "for the logical connectives"});
      start(col);
      s.tokens.push_back({kind, std::string(1, c), std::string(1, c), col, 1});
      ++i;
    }
    finish(out, s);
  }
  return out;
}

}  // namespace mnemo::english
