#include "io/aut.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <string_view>
#include <unordered_map>

#include "diag/diagnostic.hpp"
#include "io/text_file.hpp"

namespace mnemo {

namespace {

void append_number(std::string& out, std::size_t n) {
  char buffer[24];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, n);
  out.append(buffer, end);
}

}  // namespace

std::string write_aut(const Controller& controller) {
  std::string out;
  for (std::size_t s = 0; s < controller.states.size(); ++s) {
    const ControllerState& state = controller.states[s];
    out += "State ";
    append_number(out, s);
    out += " with rank ";
    out += state.rank.empty() ? "0" : state.rank;
    out += " -> <";
    for (std::size_t v = 0; v < controller.variables.size(); ++v) {
      if (v > 0) out += ", ";
      out += controller.variables[v];
      out += (v < state.valuation.size() && state.valuation[v]) ? ":1" : ":0";
    }
    out += ">\n\t";
    if (state.successors.empty()) {
      out += "With no successors.\n";
      continue;
    }
    out += "With successors : ";
    for (std::size_t i = 0; i < state.successors.size(); ++i) {
      if (i > 0) out += ", ";
      append_number(out, static_cast<std::size_t>(state.successors[i]));
    }
    out += "\n";
  }
  return out;
}

namespace {

constexpr const char* kStateShape = "a state reads 'State N with rank R -> <name:0, name:1, ...>'";
constexpr const char* kSuccessorShape = "its successors read 'With successors : 1, 2' or 'With no successors.'";

bool blank(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

// One line of the file with a read position; every failure names the line and column.
class LineCursor {
 public:
  LineCursor(const std::string& file, int line_no, const std::string& line)
      : file_(file), line_no_(line_no), line_(line) {}

  void skip_blanks() {
    while (pos_ < line_.size() && blank(line_[pos_])) ++pos_;
  }
  bool at_end() {
    skip_blanks();
    return pos_ >= line_.size();
  }
  std::size_t pos() const { return pos_; }
  int line_no() const { return line_no_; }
  bool peek(char c) {
    skip_blanks();
    return pos_ < line_.size() && line_[pos_] == c;
  }
  bool try_word(std::string_view word) {
    skip_blanks();
    if (line_.compare(pos_, word.size(), word) != 0) return false;
    pos_ += word.size();
    return true;
  }
  void expect(std::string_view word, const char* note) {
    if (!try_word(word)) fail_here("expected '" + std::string(word) + "'", {note});
  }

  // A non-negative decimal number.
  int number(const char* what, const char* note) {
    skip_blanks();
    std::size_t start = pos_;
    while (pos_ < line_.size() && std::isdigit(static_cast<unsigned char>(line_[pos_]))) ++pos_;
    int value = 0;
    auto [ptr, ec] = std::from_chars(line_.data() + start, line_.data() + pos_, value);
    if (start == pos_) fail_here(std::string("expected ") + what, {note});
    if (ec != std::errc() || ptr != line_.data() + pos_) fail(start, pos_ - start, std::string(what) + " is too large");
    return value;
  }

  // The text up to (not including) `stop`, trimmed; the cursor is left on `stop`.
  std::string until(std::string_view stop, const char* what, const char* note) {
    std::size_t found = line_.find(stop, pos_);
    if (found == std::string::npos) fail_here("expected '" + std::string(stop) + "' after " + what, {note});
    std::size_t b = pos_, e = found;
    while (b < e && blank(line_[b])) ++b;
    while (e > b && blank(line_[e - 1])) --e;
    pos_ = found;
    return line_.substr(b, e - b);
  }

  // A variable name: everything up to ':' (names of slugs and LTLMoP contain no ':' ',' '<' '>').
  std::string name() {
    skip_blanks();
    std::size_t start = pos_;
    while (pos_ < line_.size() && !blank(line_[pos_]) && std::string_view(":,<>").find(line_[pos_]) == std::string_view::npos)
      ++pos_;
    if (start == pos_) fail_here("expected a variable name", {kStateShape});
    return line_.substr(start, pos_ - start);
  }

  bool bit() {
    skip_blanks();
    if (pos_ < line_.size() && (line_[pos_] == '0' || line_[pos_] == '1')) return line_[pos_++] == '1';
    fail_here("expected the value 0 or 1", {kStateShape});
  }

  void expect_end(const char* after) {
    if (!at_end()) {
      std::size_t e = pos_;
      while (e < line_.size() && !blank(line_[e])) ++e;
      fail(pos_, e - pos_, "stray text '" + line_.substr(pos_, e - pos_) + "' after " + after);
    }
  }

  SourceLocation at(std::size_t start, std::size_t length) const {
    return SourceLocation{file_, line_no_, static_cast<int>(start) + 1, std::max<int>(1, static_cast<int>(length)), line_};
  }
  [[noreturn]] void fail(std::size_t start, std::size_t length, const std::string& message,
                         std::vector<std::string> notes = {}) const {
    throw InputError(at(start, length), message, std::move(notes));
  }
  [[noreturn]] void fail_here(const std::string& message, std::vector<std::string> notes = {}) {
    skip_blanks();
    std::size_t e = pos_;
    while (e < line_.size() && !blank(line_[e])) ++e;
    fail(pos_, e - pos_, message + (pos_ < line_.size() ? ", found '" + line_.substr(pos_, e - pos_) + "'" : ""),
         std::move(notes));
  }

 private:
  const std::string& file_;
  int line_no_;
  const std::string& line_;
  std::size_t pos_ = 0;
};

// Controllers run to millions of transitions: a successor keeps only where it is, and its line's
// text is looked up again for a diagnostic.
struct Successor {
  int number;
  int line;
  int column;  // 1-based
  int length;
};

struct ParsedState {
  int number = 0;
  SourceLocation where;  // the "State" keyword
  ControllerState state;
  std::vector<Successor> successors;
};

class AutParser {
 public:
  explicit AutParser(const std::string& file) : file_(file) {}

  Controller parse(const std::string& text) {
    text_ = &text;
    int line_no = 0;
    std::size_t pos = 0;
    std::string line;
    while (pos < text.size()) {
      std::size_t end = text.find('\n', pos);
      if (end == std::string::npos) end = text.size();
      line = text.substr(pos, end - pos);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      ++line_no;
      line_starts_.push_back(pos);
      parse_line(line, line_no);
      pos = end + 1;
    }
    if (awaiting_successors_) {
      const ParsedState& last = states_.back();
      throw InputError(SourceLocation{file_, line_no, static_cast<int>(line.size()) + 1, 1, line},
                       "the file ends before the successors of state " + std::to_string(last.number),
                       {kSuccessorShape, "the file may be truncated"});
    }
    return build();
  }

 private:
  void parse_line(const std::string& line, int line_no) {
    LineCursor cur(file_, line_no, line);
    if (cur.at_end()) return;
    if (cur.try_word("State")) {
      if (awaiting_successors_)
        cur.fail(0, 5, "expected the successors of state " + std::to_string(states_.back().number) + " before the next state",
                 {kSuccessorShape});
      parse_state(cur);
      awaiting_successors_ = true;
    } else if (cur.try_word("With")) {
      if (!awaiting_successors_)
        cur.fail(cur.pos() - 4, 4, "a successor line without a state before it", {kStateShape});
      parse_successors(cur);
      awaiting_successors_ = false;
    } else {
      cur.fail_here(awaiting_successors_ ? "expected the successors of state " + std::to_string(states_.back().number)
                                         : "expected 'State'",
                    {awaiting_successors_ ? kSuccessorShape : kStateShape});
    }
  }

  void parse_state(LineCursor& cur) {
    ParsedState s;
    s.where = cur.at(cur.pos() - 5, 5);
    s.number = cur.number("a state number", kStateShape);
    cur.expect("with", kStateShape);
    cur.expect("rank", kStateShape);
    std::size_t rank_at = cur.pos();
    s.state.rank = cur.until("->", "the rank", kStateShape);
    if (s.state.rank.empty()) cur.fail(rank_at, 1, "expected a rank before '->'", {kStateShape});
    cur.expect("->", kStateShape);
    cur.expect("<", kStateShape);
    std::size_t column = 0;
    bool first_state = states_.empty();
    if (!cur.peek('>')) {
      while (true) {
        cur.skip_blanks();
        std::size_t name_at = cur.pos();
        std::string name = cur.name();
        if (first_state) {
          variables_.push_back(name);
        } else if (column >= variables_.size() || variables_[column] != name) {
          std::string expected = column < variables_.size() ? "'" + variables_[column] + "'" : "'>'";
          cur.fail(name_at, name.size(),
                   "variable '" + name + "' where the first state (line " + std::to_string(states_[0].where.line) +
                       ") has " + expected,
                   {"every state lists the same variables in the same order"});
        }
        cur.expect(":", kStateShape);
        s.state.valuation.push_back(cur.bit());
        ++column;
        if (!cur.try_word(",")) break;
      }
    }
    if (!first_state && column < variables_.size() && cur.peek('>'))
      cur.fail_here("expected variable '" + variables_[column] + "'",
                    {"every state lists the same variables in the same order"});
    cur.expect(">", kStateShape);
    cur.expect_end("the state's variables");
    states_.push_back(std::move(s));
  }

  void parse_successors(LineCursor& cur) {
    ParsedState& s = states_.back();
    if (cur.try_word("no")) {
      cur.expect("successors", kSuccessorShape);
      cur.try_word(".");
      cur.expect_end("'With no successors.'");
      return;
    }
    cur.expect("successors", kSuccessorShape);
    cur.expect(":", kSuccessorShape);
    if (cur.at_end()) return;  // slugs writes a dead end as an empty list
    while (true) {
      cur.skip_blanks();
      std::size_t at = cur.pos();
      int n = cur.number("a state number", kSuccessorShape);
      s.successors.push_back({n, cur.line_no(), static_cast<int>(at) + 1, static_cast<int>(cur.pos() - at)});
      if (cur.at_end()) break;
      cur.expect(",", kSuccessorShape);
    }
  }

  // States are numbered by their order of appearance in increasing state number, which keeps the
  // numbers of files numbered 0..n-1 (all that slugs, JTLV and LTLMoP write).
  Controller build() {
    std::vector<std::size_t> order(states_.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return states_[a].number < states_[b].number; });
    std::unordered_map<int, int> index;
    for (std::size_t k = 0; k < order.size(); ++k) {
      const ParsedState& s = states_[order[k]];
      auto [it, fresh] = index.emplace(s.number, static_cast<int>(k));
      if (!fresh) {
        const ParsedState& other = states_[order[k - 1]];
        const ParsedState& later = other.where.line > s.where.line ? other : s;
        const ParsedState& earlier = other.where.line > s.where.line ? s : other;
        throw InputError(later.where, "state " + std::to_string(s.number) + " is defined twice",
                         {"it is first defined on line " + std::to_string(earlier.where.line)});
      }
    }
    Controller c;
    c.variables = variables_;
    c.states.reserve(states_.size());
    for (std::size_t k : order) {
      ParsedState& s = states_[k];
      for (const Successor& succ : s.successors) {
        auto it = index.find(succ.number);
        if (it == index.end())
          throw InputError(SourceLocation{file_, succ.line, succ.column, succ.length, line_text(succ.line)}, "successor " + std::to_string(succ.number) + " is not a state of this file",
                           {"every successor must be defined by a 'State " + std::to_string(succ.number) + " ...' line"});
        s.state.successors.push_back(it->second);
      }
      c.states.push_back(std::move(s.state));
    }
    return c;
  }

  std::string line_text(int line) const {
    std::size_t start = line_starts_[static_cast<std::size_t>(line - 1)];
    std::size_t end = text_->find('\n', start);
    std::string t = text_->substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (!t.empty() && t.back() == '\r') t.pop_back();
    return t;
  }

  const std::string& file_;
  const std::string* text_ = nullptr;
  std::vector<std::size_t> line_starts_;  // offset of each line in text_
  std::vector<std::string> variables_;
  std::vector<ParsedState> states_;
  bool awaiting_successors_ = false;
};

}  // namespace

Controller parse_aut(const std::string& text, const std::string& file) { return AutParser(file).parse(text); }

Controller read_aut(const std::string& path) { return parse_aut(read_text_file(path), path); }

}  // namespace mnemo
