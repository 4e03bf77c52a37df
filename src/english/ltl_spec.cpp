#include "english/ltl_spec.hpp"

#include <cctype>
#include <optional>

#include "io/text_file.hpp"  // trim

namespace mnemo::english {

namespace {

// Deeper nesting is refused rather than risking the stack (the fuzz tests write such lines).
constexpr int kMaxDepth = 300;

const char* kShapes = "GR(1) conjuncts are: a formula of the current state (initial), [](...) over the current "
                      "and next(...) state (safety), []<>(...) (liveness)";

struct Tok {
  std::string text;  // an operator, a word, or "" at the end of the line
  int column = 1;    // 1-based
  int length = 1;
};

struct Node {
  enum Kind { Atom, True, False, Not, And, Or, Implies, Iff, Next, Always, Eventually } kind = Atom;
  int var = -1;
  bool sensor = false;  // Atom: an environment proposition
  std::vector<Node> kids;
  int column = 1, length = 1;  // the token that made it
};

class LineReader {
 public:
  LineReader(const ltlmop::SpecLine& line, const std::string& text, const std::string& file, const Vocabulary& v,
             const std::vector<std::string>& bits)
      : line_(line), text_(text), file_(file), v_(v), bits_(bits) {
    tokenize();
  }

  Node formula() {
    Node n = iff(0);
    if (!peek().text.empty()) {
      fail(peek(), "unexpected '" + peek().text + "'",
           {"expected '&', '|', '->', '<->' or the end of the line", "each line is one formula; the lines of a part are conjoined"});
    }
    return n;
  }

  // The conjunct's part and formula; `env` for the environment's part of the file.
  LtlConjunct classify(const Node& n, bool env) {
    if (n.kind == Node::Always && n.kids[0].kind == Node::Eventually) {
      return {env ? Part::EnvLiveness : Part::SysLiveness, build(n.kids[0].kids[0], false, true, env)};
    }
    if (n.kind == Node::Always) return {env ? Part::EnvTrans : Part::SysTrans, build(n.kids[0], false, false, env)};
    Formula f = build(n, false, false, env, /*initial=*/true);
    return {env ? Part::EnvInit : Part::SysInit, f};
  }

  static void flatten(const Node& n, std::vector<const Node*>& out) {
    if (n.kind == Node::And) {
      for (const Node& k : n.kids) flatten(k, out);
      return;
    }
    out.push_back(&n);
  }

  [[noreturn]] void fail(int column, int length, const std::string& message, std::vector<std::string> notes = {}) const {
    throw InputError(SourceLocation{file_, line_.line, column, std::max(1, length), line_.text}, message, std::move(notes));
  }
  [[noreturn]] void fail(const Tok& t, const std::string& message, std::vector<std::string> notes = {}) const {
    fail(t.column, t.length, message, std::move(notes));
  }

 private:
  void tokenize() {
    std::size_t i = 0;
    while (i < text_.size()) {
      char c = text_[i];
      int column = static_cast<int>(i) + 1;
      if (std::isspace(static_cast<unsigned char>(c))) { ++i; continue; }
      static const char* ops[] = {"<->", "->", "[]", "<>", "(", ")", "!", "&", "|"};
      bool matched = false;
      for (const char* op : ops) {
        std::string s(op);
        if (text_.compare(i, s.size(), s) == 0) {
          tokens_.push_back({s, column, static_cast<int>(s.size())});
          i += s.size();
          matched = true;
          break;
        }
      }
      if (matched) continue;
      if (std::isalnum(static_cast<unsigned char>(c)) || c == '_') {
        std::size_t b = i;
        while (i < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[i])) || text_[i] == '_' || text_[i] == '.')) ++i;
        tokens_.push_back({text_.substr(b, i - b), column, static_cast<int>(i - b)});
        continue;
      }
      fail(column, 1, std::string("unexpected character '") + c + "'",
           {"parser: ltl formulas use [] <> next( ) ! & | -> <-> TRUE FALSE and e.sensor / s.action / s.region"});
    }
    tokens_.push_back({"", static_cast<int>(text_.size()) + 1, 1});
  }

  const Tok& peek() const { return tokens_[pos_]; }
  void expect(const std::string& what) {
    if (peek().text != what) {
      fail(peek(), "expected '" + what + "'" + (peek().text.empty() ? " before the end of the line" : ", found '" + peek().text + "'"));
    }
    ++pos_;
  }
  void check_depth(int depth) const {
    if (depth > kMaxDepth) fail(peek(), "formula nested too deeply", {"more than " + std::to_string(kMaxDepth) + " levels"});
  }
  static Node node(Node::Kind kind, const Tok& t, std::vector<Node> kids = {}) {
    Node n;
    n.kind = kind;
    n.column = t.column;
    n.length = t.length;
    n.kids = std::move(kids);
    return n;
  }

  // Precedence as JTLV's: <-> lowest, then -> (right associative), |, &, then the unary operators.
  Node iff(int depth) {
    check_depth(depth);
    Node lhs = implies(depth);
    while (peek().text == "<->") {
      Tok op = tokens_[pos_++];
      lhs = node(Node::Iff, op, {std::move(lhs), implies(depth)});
    }
    return lhs;
  }
  Node implies(int depth) {
    std::vector<Node> operands{disjunction(depth)};
    std::vector<Tok> ops;
    while (peek().text == "->") {
      ops.push_back(tokens_[pos_++]);
      operands.push_back(disjunction(depth));
    }
    Node rhs = std::move(operands.back());
    for (std::size_t i = ops.size(); i-- > 0;) rhs = node(Node::Implies, ops[i], {std::move(operands[i]), std::move(rhs)});
    return rhs;
  }
  Node disjunction(int depth) {
    Node lhs = conjunction(depth);
    while (peek().text == "|") {
      Tok op = tokens_[pos_++];
      lhs = node(Node::Or, op, {std::move(lhs), conjunction(depth)});
    }
    return lhs;
  }
  Node conjunction(int depth) {
    Node lhs = unary(depth);
    while (peek().text == "&") {
      Tok op = tokens_[pos_++];
      lhs = node(Node::And, op, {std::move(lhs), unary(depth)});
    }
    return lhs;
  }
  Node unary(int depth) {
    check_depth(depth);
    Tok t = peek();
    if (t.text == "!") {
      ++pos_;
      return node(Node::Not, t, {unary(depth + 1)});
    }
    if (t.text == "[]" || t.text == "<>") {
      ++pos_;
      return node(t.text == "[]" ? Node::Always : Node::Eventually, t, {unary(depth + 1)});
    }
    if (t.text == "(") {
      ++pos_;
      Node inner = iff(depth + 1);
      expect(")");
      return inner;
    }
    if (t.text == "next" && tokens_[pos_ + 1].text == "(") {
      pos_ += 2;
      Node inner = iff(depth + 1);
      expect(")");
      return node(Node::Next, t, {std::move(inner)});
    }
    if (t.text.empty()) {
      fail(t, "unexpected end of the formula",
           {"expected a proposition (e.sensor, s.action, s.region), TRUE, FALSE, '!', '(', [], <> or next(...)"});
    }
    if (!std::isalnum(static_cast<unsigned char>(t.text[0])) && t.text[0] != '_') {
      fail(t, "unexpected '" + t.text + "'",
           {"expected a proposition (e.sensor, s.action, s.region), TRUE, FALSE, '!', '(', [], <> or next(...)"});
    }
    ++pos_;
    if (t.text == "TRUE" || t.text == "true") return node(Node::True, t);
    if (t.text == "FALSE" || t.text == "false") return node(Node::False, t);
    return atom(t);
  }

  Node atom(const Tok& t) {
    char prefix = 0;
    std::string name = t.text;
    if (name.size() > 2 && (name.rfind("e.", 0) == 0 || name.rfind("s.", 0) == 0)) {
      prefix = name[0];
      name = name.substr(2);
    }
    Node n = node(Node::Atom, t);
    int var = v_.find(name);
    if (var >= 0 && v_[var].kind != PropKind::Stay) {
      n.var = var;
      n.sensor = v_[var].kind == PropKind::Sensor;
    } else {
      for (std::size_t i = 0; i < bits_.size(); ++i)
        if (bits_[i] == name) n.var = static_cast<int>(v_.propositions().size() + i);
    }
    if (n.var < 0) {
      for (const auto& d : v_.disabled)
        if (d == name) fail(t, "'" + name + "' is disabled in this task", {"it is declared with 0; write '" + name + ", 1' to use it"});
      std::vector<std::string> known;
      for (const auto& p : v_.propositions())
        if (p.kind != PropKind::Stay) known.push_back(p.name);
      known.insert(known.end(), bits_.begin(), bits_.end());
      std::vector<std::string> notes;
      if (auto close = closest_name(name, known); !close.empty()) notes.push_back("did you mean '" + spelled(close) + "'?");
      notes.push_back("a name is a sensor (e.x), an action, a custom proposition, a region or a region bit (s.x)");
      fail(t, "unknown proposition '" + name + "'", notes);
    }
    if (prefix != 0 && (prefix == 'e') != n.sensor) {
      fail(t, "'" + name + "' is " + (n.sensor ? "a sensor" : "a robot proposition") + ", not " +
                  (prefix == 'e' ? "the environment's" : "the robot's"),
           {"write " + spelled(name)});
    }
    return n;
  }

  std::string spelled(const std::string& name) const {
    int var = v_.find(name);
    return std::string(var >= 0 && v_[var].kind == PropKind::Sensor ? "e." : "s.") + name;
  }

  // The formula of a node under no temporal operator: `primed` under next(...); `liveness` inside
  // []<>; `initial` outside any [].
  Formula build(const Node& n, bool primed, bool liveness, bool env, bool initial = false) {
    switch (n.kind) {
      case Node::True: return f_true();
      case Node::False: return f_false();
      case Node::Atom:
        if (env && initial && !n.sensor)
          fail(n.column, n.length, "the environment's initial condition reads the robot's '" + text(n) + "'",
               {"the environment's part (above the line of dashes) starts with its sensors only; move this line below it"});
        if (env && primed && !n.sensor && !liveness)
          fail(n.column, n.length, "the environment's safety reads the robot's next '" + text(n) + "'",
               {"the environment cannot see the robot's next move: read it now (without next)"});
        return f_atom(n.var, primed);
      case Node::Not: return f_not(build(n.kids[0], primed, liveness, env, initial));
      case Node::And: return f_and(build(n.kids[0], primed, liveness, env, initial), build(n.kids[1], primed, liveness, env, initial));
      case Node::Or: return f_or(build(n.kids[0], primed, liveness, env, initial), build(n.kids[1], primed, liveness, env, initial));
      case Node::Implies:
        return f_implies(build(n.kids[0], primed, liveness, env, initial), build(n.kids[1], primed, liveness, env, initial));
      case Node::Iff: return f_iff(build(n.kids[0], primed, liveness, env, initial), build(n.kids[1], primed, liveness, env, initial));
      case Node::Next:
        if (primed) fail(n.column, n.length, "next(next(...)) is not GR(1)", {"a safety relates the current state and the next one only"});
        if (initial) fail(n.column, n.length, "next(...) in an initial condition", {"write [](...) for a safety", kShapes});
        return build(n.kids[0], true, liveness, env, initial);
      case Node::Always:
      case Node::Eventually:
        fail(n.column, n.length, std::string("'") + (n.kind == Node::Always ? "[]" : "<>") + "' here is outside GR(1)", {kShapes});
    }
    return f_false();
  }

  std::string text(const Node& n) const {
    return text_.substr(static_cast<std::size_t>(n.column - 1), static_cast<std::size_t>(n.length));
  }

  const ltlmop::SpecLine& line_;
  std::string text_;  // the line without its comment
  std::string file_;
  const Vocabulary& v_;
  const std::vector<std::string>& bits_;
  std::vector<Tok> tokens_;
  std::size_t pos_ = 0;
};

std::string without_comment(const std::string& line) { return line.substr(0, line.find('#')); }

bool is_dashes(const std::string& text) {
  std::string t = trim(text);
  return !t.empty() && t.find_first_not_of('-') == std::string::npos;
}

}  // namespace

std::vector<LtlLine> read_ltl_spec(const std::vector<ltlmop::SpecLine>& lines, const std::string& file,
                                   const Vocabulary& vocabulary, const std::vector<std::string>& bits) {
  std::size_t split = lines.size();
  for (std::size_t i = 0; i < lines.size() && split == lines.size(); ++i)
    if (is_dashes(without_comment(lines[i].text))) split = i;
  if (split == lines.size()) {
    SourceLocation where = lines.empty() ? SourceLocation::whole_file(file)
                                         : SourceLocation{file, lines.front().line, 0, 1, lines.front().text};
    for (const auto& l : lines)
      if (!trim(without_comment(l.text)).empty()) {
        where = {file, l.line, 0, 1, l.text};
        break;
      }
    throw InputError(where, "parser: ltl needs a line of dashes between the environment's formulas and the robot's",
                     {"the Spec section is the environment's assumptions, a line '----', then the robot's guarantees "
                      "(LTLMoP's specCompiler splits it there)",
                      "with no assumptions, start the section with the line of dashes"});
  }
  std::vector<LtlLine> out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i == split) continue;
    std::string text = without_comment(lines[i].text);
    std::size_t b = text.find_first_not_of(" \t\r");
    if (b == std::string::npos) continue;
    std::size_t e = text.find_last_not_of(" \t\r");
    LineReader reader(lines[i], text, file, vocabulary, bits);
    LtlLine line;
    line.where = {file, lines[i].line, static_cast<int>(b) + 1, static_cast<int>(e - b + 1), lines[i].text};
    line.text = text.substr(b, e - b + 1);
    Node n = reader.formula();
    std::vector<const Node*> conjuncts;
    LineReader::flatten(n, conjuncts);
    for (const Node* c : conjuncts) {
      LtlConjunct conjunct = reader.classify(*c, i < split);
      if (conjunct.formula->op == Op::True) continue;  // TRUE, [](TRUE), []<>(TRUE): nothing required
      line.conjuncts.push_back(std::move(conjunct));
    }
    out.push_back(std::move(line));
  }
  return out;
}

}  // namespace mnemo::english
