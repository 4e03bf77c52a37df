// Line-level syntax shared by LTLMoP's file readers (.spec, .regions): both are sections of
// `Header: # comment` lines followed by values, one a line.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "diag/diagnostic.hpp"
#include "io/text_file.hpp"  // trim

namespace mnemo::ltlmop {

struct TextLine {
  int number = 0;    // 1-based
  std::string text;  // without the newline (and without a Windows '\r')
};

std::vector<TextLine> split_lines(const std::string& text);
bool is_blank(const std::string& s);
bool is_comment(const std::string& s);  // first non-blank character is '#'

// `Word:` optionally followed by `# comment`, nothing else: the header's word, else nullopt.
// A `key: value` line (CompileOptions) is not a header because something follows the colon.
std::optional<std::string> header_word(const std::string& line);
// `=== WORD ===` with any number (>= 1) of '=' on each side: the word, else nullopt.
std::optional<std::string> section_word(const std::string& line);

// A location underlining `length` characters of a line from the 0-based offset `start`.
SourceLocation at(const std::string& file, const TextLine& line, std::size_t start, std::size_t length);
// The 0-based offset where `token` begins in `line` (searching from `from`), or 0 if absent.
std::size_t offset_of(const std::string& line, const std::string& token, std::size_t from = 0);

bool is_identifier(const std::string& s);

}  // namespace mnemo::ltlmop
