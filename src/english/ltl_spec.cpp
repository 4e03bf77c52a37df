#include "english/ltl_spec.hpp"

#include "io/text_file.hpp"  // trim
#include "ltlmop/ltl_syntax.hpp"

namespace mnemo::english {

namespace {

const char* kShapes = "GR(1) conjuncts are: a formula of the current state (initial), [](...) over the current "
                      "and next(...) state (safety), []<>(...) (liveness)";

const ltlmop::LtlDialect kSpecLtl{
    false, false, "parser: ltl formulas use [] <> next( ) ! & | -> <-> TRUE FALSE and e.sensor / s.action / s.region",
    "expected a proposition (e.sensor, s.action, s.region), TRUE, FALSE, '!', '(', [], <> or next(...)"};

using ltlmop::LtlNode;

// One line of the Spec section over the shared grammar (ltlmop/ltl_syntax.hpp): its conjuncts
// sorted into GR(1)'s parts, names resolved in the task's vocabulary.
class LineReader {
 public:
  LineReader(const ltlmop::SpecLine& line, const std::string& text, const std::string& file, const Vocabulary& v,
             const std::vector<std::string>& bits)
      : line_(line), file_(file), v_(v), bits_(bits),
        parser_(text, [this](std::size_t offset, std::size_t length) { return where(offset, length); }, kSpecLtl) {}

  LtlNode formula() {
    LtlNode n = parser_.formula();
    if (!parser_.peek().text.empty()) {
      parser_.fail(parser_.peek(), "unexpected '" + parser_.peek().text + "'",
                   {"expected '&', '|', '->', '<->' or the end of the line", "each line is one formula; the lines of a part are conjoined"});
    }
    return n;
  }

  // The conjunct's part and formula; `env` for the environment's part of the file.
  LtlConjunct classify(const LtlNode& n, bool env) {
    if (n.kind == LtlNode::Always && n.kids[0].kind == LtlNode::Eventually) {
      return {env ? Part::EnvLiveness : Part::SysLiveness, build(n.kids[0].kids[0], false, true, env)};
    }
    if (n.kind == LtlNode::Always) return {env ? Part::EnvTrans : Part::SysTrans, build(n.kids[0], false, false, env)};
    Formula f = build(n, false, false, env, /*initial=*/true);
    return {env ? Part::EnvInit : Part::SysInit, f};
  }

 private:
  SourceLocation where(std::size_t offset, std::size_t length) const {
    return SourceLocation{file_, line_.line, static_cast<int>(offset) + 1, static_cast<int>(length), line_.text};
  }
  [[noreturn]] void fail(const LtlNode& n, const std::string& message, std::vector<std::string> notes = {}) const {
    parser_.fail(n.offset, n.length, message, std::move(notes));
  }

  struct Resolved {
    int var = -1;
    bool sensor = false;
  };

  Resolved resolve(const LtlNode& n) const {
    char prefix = 0;
    std::string name = n.name;
    if (name.size() > 2 && (name.rfind("e.", 0) == 0 || name.rfind("s.", 0) == 0)) {
      prefix = name[0];
      name = name.substr(2);
    }
    Resolved r;
    const int var = v_.find(name);
    if (var >= 0 && v_[var].kind != PropKind::Stay) {
      r.var = var;
      r.sensor = v_[var].kind == PropKind::Sensor;
    } else {
      for (std::size_t i = 0; i < bits_.size(); ++i)
        if (bits_[i] == name) r.var = static_cast<int>(v_.propositions().size() + i);
    }
    if (r.var < 0) {
      for (const auto& d : v_.disabled)
        if (d == name) fail(n, "'" + name + "' is disabled in this task", {"it is declared with 0; write '" + name + ", 1' to use it"});
      std::vector<std::string> known;
      for (const auto& p : v_.propositions())
        if (p.kind != PropKind::Stay) known.push_back(p.name);
      known.insert(known.end(), bits_.begin(), bits_.end());
      std::vector<std::string> notes;
      if (auto close = closest_name(name, known); !close.empty()) notes.push_back("did you mean '" + spelled(close) + "'?");
      notes.push_back("a name is a sensor (e.x), an action, a custom proposition, a region or a region bit (s.x)");
      fail(n, "unknown proposition '" + name + "'", notes);
    }
    if (prefix != 0 && (prefix == 'e') != r.sensor) {
      fail(n, "'" + name + "' is " + (r.sensor ? "a sensor" : "a robot proposition") + ", not " +
                  (prefix == 'e' ? "the environment's" : "the robot's"),
           {"write " + spelled(name)});
    }
    return r;
  }

  std::string spelled(const std::string& name) const {
    int var = v_.find(name);
    return std::string(var >= 0 && v_[var].kind == PropKind::Sensor ? "e." : "s.") + name;
  }

  // The formula of a node under no temporal operator: `primed` under next(...); `liveness` inside
  // []<>; `initial` outside any [].
  Formula build(const LtlNode& n, bool primed, bool liveness, bool env, bool initial = false) {
    auto kid = [&](std::size_t i) { return build(n.kids[i], primed, liveness, env, initial); };
    switch (n.kind) {
      case LtlNode::True: return f_true();
      case LtlNode::False: return f_false();
      case LtlNode::Atom: {
        const Resolved r = resolve(n);
        if (env && initial && !r.sensor)
          fail(n, "the environment's initial condition reads the robot's '" + n.name + "'",
               {"the environment's part (above the line of dashes) starts with its sensors only; move this line below it"});
        if (env && primed && !r.sensor && !liveness)
          fail(n, "the environment's safety reads the robot's next '" + n.name + "'",
               {"the environment cannot see the robot's next move: read it now (without next)"});
        return f_atom(r.var, primed);
      }
      case LtlNode::Not: return f_not(kid(0));
      case LtlNode::And: return f_and(kid(0), kid(1));
      case LtlNode::Or: return f_or(kid(0), kid(1));
      case LtlNode::Implies: return f_implies(kid(0), kid(1));
      case LtlNode::Iff: return f_iff(kid(0), kid(1));
      case LtlNode::Next:
        if (primed) fail(n, "next(next(...)) is not GR(1)", {"a safety relates the current state and the next one only"});
        if (initial) fail(n, "next(...) in an initial condition", {"write [](...) for a safety", kShapes});
        return build(n.kids[0], true, liveness, env, initial);
      case LtlNode::Always:
      case LtlNode::Eventually: break;
    }
    fail(n, std::string("'") + (n.kind == LtlNode::Always ? "[]" : "<>") + "' here is outside GR(1)", {kShapes});
  }

  const ltlmop::SpecLine& line_;
  std::string file_;
  const Vocabulary& v_;
  const std::vector<std::string>& bits_;
  ltlmop::LtlParser parser_;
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
    const LtlNode n = reader.formula();
    std::vector<const LtlNode*> conjuncts;
    ltlmop::flatten_and(n, conjuncts);
    for (const LtlNode* c : conjuncts) {
      LtlConjunct conjunct = reader.classify(*c, i < split);
      if (conjunct.formula->op == Op::True) continue;  // TRUE, [](TRUE), []<>(TRUE): nothing required
      line.conjuncts.push_back(std::move(conjunct));
    }
    out.push_back(std::move(line));
  }
  return out;
}

}  // namespace mnemo::english
