#include "ltlmop/lines.hpp"

#include <algorithm>
#include <cctype>

namespace mnemo::ltlmop {

std::vector<TextLine> split_lines(const std::string& text) {
  std::vector<TextLine> out;
  std::size_t pos = 0;
  int number = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    out.push_back({++number, std::move(line)});
    pos = end + 1;
  }
  return out;
}

bool is_blank(const std::string& s) { return trim(s).empty(); }

bool is_comment(const std::string& s) {
  std::string t = trim(s);
  return !t.empty() && t[0] == '#';
}

std::optional<std::string> header_word(const std::string& line) {
  std::size_t i = 0;
  while (i < line.size() && (std::isalnum(static_cast<unsigned char>(line[i])) || line[i] == '_')) ++i;
  if (i == 0 || i >= line.size() || line[i] != ':') return std::nullopt;
  if (!std::isalpha(static_cast<unsigned char>(line[0]))) return std::nullopt;
  std::string rest = trim(line.substr(i + 1));
  if (!rest.empty() && rest[0] != '#') return std::nullopt;
  return line.substr(0, i);
}

std::optional<std::string> section_word(const std::string& line) {
  std::string t = trim(line);
  if (t.size() < 3 || t.front() != '=' || t.back() != '=') return std::nullopt;
  std::size_t b = t.find_first_not_of('=');
  std::size_t e = t.find_last_not_of('=');
  if (b == std::string::npos) return std::nullopt;
  std::string word = trim(t.substr(b, e - b + 1));
  if (word.empty() || word.find('=') != std::string::npos) return std::nullopt;
  return word;
}

SourceLocation at(const std::string& file, const TextLine& line, std::size_t start, std::size_t length) {
  return SourceLocation{file, line.number, static_cast<int>(start) + 1,
                        static_cast<int>(std::max<std::size_t>(1, length)), line.text};
}

std::size_t offset_of(const std::string& line, const std::string& token, std::size_t from) {
  if (token.empty()) return std::min(from, line.size());
  std::size_t p = line.find(token, from);
  return p == std::string::npos ? 0 : p;
}

bool is_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

}  // namespace mnemo::ltlmop
