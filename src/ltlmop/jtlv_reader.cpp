// Reads LTLMoP's .smv/.ltl pair back (see jtlv.hpp).
#include "ltlmop/jtlv.hpp"

#include <cctype>
#include <optional>

#include "io/text_file.hpp"
#include "ltlmop/lines.hpp"

namespace mnemo::ltlmop {

namespace {

enum class Temporal { None, Always, AlwaysEventually };

// Deeper nesting is refused rather than risking the stack: the writer never nests deeper than a
// formula's alternation of operators, and LTLMoP's formulas nest a few levels.
constexpr int kMaxDepth = 300;

struct Token {
  std::string text;  // "(", ")", "!", "&", "|", "->", "<->", "[]", "[]<>", ";", or a word
  std::size_t offset;
};

class LtlReader {
 public:
  LtlReader(const std::string& text, const std::string& file, Gr1Spec& spec)
      : text_(text), file_(file), spec_(spec), lines_(split_lines(text)) {
    line_start_.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i)
      if (text[i] == '\n') line_start_.push_back(i + 1);
    tokenize();
  }

  void read() {
    int blocks = 0;
    while (peek().text == "LTLSPEC") {
      ++pos_;
      Owner owner = blocks == 0 ? Owner::Env : Owner::Sys;
      if (blocks >= 2) throw error(peek(), "a third LTLSPEC", {"JTLV's input has the assumptions, then the guarantees"});
      conjuncts(owner);
      expect(";");
      ++blocks;
    }
    if (peek().text != "<end>") throw error(peek(), "expected 'LTLSPEC'", {});
    if (blocks != 2) throw error(peek(), "expected two LTLSPEC blocks (assumptions, then guarantees)", {});
  }

 private:
  struct Parsed {
    Formula f;
    Temporal temporal = Temporal::None;
    std::size_t offset = 0;
  };

  void tokenize() {
    std::size_t i = 0;
    while (i < text_.size()) {
      char c = text_[i];
      if (std::isspace(static_cast<unsigned char>(c))) { ++i; continue; }
      if (c == '-' && i + 1 < text_.size() && text_[i + 1] == '-') {
        while (i < text_.size() && text_[i] != '\n') ++i;
        continue;
      }
      static const char* ops[] = {"[]<>", "<->", "->", "[]", "(", ")", "!", "&", "|", ";"};
      bool matched = false;
      for (const char* op : ops) {
        std::string s(op);
        if (text_.compare(i, s.size(), s) == 0) {
          tokens_.push_back({s, i});
          i += s.size();
          matched = true;
          break;
        }
      }
      if (matched) continue;
      if (std::isalnum(static_cast<unsigned char>(c)) || c == '_') {
        std::size_t b = i;
        while (i < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[i])) || text_[i] == '_' || text_[i] == '.')) ++i;
        tokens_.push_back({text_.substr(b, i - b), b});
        continue;
      }
      throw InputError(location(i, 1), std::string("unexpected character '") + c + "'",
                       {"JTLV formulas use ! & | -> <-> [] []<> next( ) TRUE FALSE and e.x / s.x"});
    }
    tokens_.push_back({"<end>", text_.size()});
  }

  SourceLocation location(std::size_t offset, std::size_t length) const {
    if (lines_.empty()) return SourceLocation::whole_file(file_);
    std::size_t i = 0;
    while (i + 1 < lines_.size() && i + 1 < line_start_.size() && line_start_[i + 1] <= offset) ++i;
    return at(file_, lines_[i], std::min(offset - line_start_[i], lines_[i].text.size()), length);
  }

  InputError error(const Token& t, const std::string& message, std::vector<std::string> notes) const {
    return InputError(location(t.offset, t.text == "<end>" ? 1 : t.text.size()), message, std::move(notes));
  }

  const Token& peek() const { return tokens_[pos_]; }
  void expect(const std::string& what) {
    if (peek().text != what) {
      throw error(peek(), "expected '" + what + "'" + (peek().text == "<end>" ? " before the end" : ", found '" + peek().text + "'"), {});
    }
    ++pos_;
  }

  // The LTLSPEC's formula: a conjunction whose conjuncts are sorted into parts.
  void conjuncts(Owner owner) {
    std::vector<Parsed> parts;
    flatten(expression(0), parts);
    for (const Parsed& p : parts) {
      if (p.f->op == Op::True) continue;  // LTLMoP's TRUE & [](TRUE) & []<>(TRUE)
      Part part = p.temporal == Temporal::AlwaysEventually ? (owner == Owner::Env ? Part::EnvLiveness : Part::SysLiveness)
                  : p.temporal == Temporal::Always         ? (owner == Owner::Env ? Part::EnvTrans : Part::SysTrans)
                                                           : (owner == Owner::Env ? Part::EnvInit : Part::SysInit);
      spec_[part].push_back({p.f, location(p.offset, 1), -1});
    }
  }

  // Top-level conjunctions are kept as a tree of Parsed until classified.
  struct Node {
    Parsed value;
    std::vector<Node> conjuncts;  // non-empty: a conjunction of these
  };

  void flatten(const Node& n, std::vector<Parsed>& out) {
    if (n.conjuncts.empty()) {
      out.push_back(n.value);
      return;
    }
    for (const Node& c : n.conjuncts) flatten(c, out);
  }

  // Precedence climbing over <-> (lowest), ->, |, & ; temporal operators only as whole conjuncts.
  Node expression(int depth) {
    check_depth(depth);
    Node lhs = implication(depth);
    while (peek().text == "<->") {
      Token op = tokens_[pos_++];
      Node rhs = implication(depth);
      lhs = leaf(f_iff(boolean(lhs, op), boolean(rhs, op)), lhs.value.offset);
    }
    return lhs;
  }
  Node implication(int depth) {
    // Right associative, folded from the right without recursion.
    std::vector<Node> operands{disjunction(depth)};
    std::vector<Token> ops;
    while (peek().text == "->") {
      ops.push_back(tokens_[pos_++]);
      operands.push_back(disjunction(depth));
    }
    Node rhs = std::move(operands.back());
    for (std::size_t i = ops.size(); i-- > 0;) {
      const Node& lhs = operands[i];
      rhs = leaf(f_implies(boolean(lhs, ops[i]), boolean(rhs, ops[i])), lhs.value.offset);
    }
    return rhs;
  }
  Node disjunction(int depth) {
    Node lhs = conjunction(depth);
    while (peek().text == "|") {
      Token op = tokens_[pos_++];
      Node rhs = conjunction(depth);
      lhs = leaf(f_or(boolean(lhs, op), boolean(rhs, op)), lhs.value.offset);
    }
    return lhs;
  }
  Node conjunction(int depth) {
    Node lhs = unary(depth);
    if (peek().text != "&") return lhs;
    Node all;
    all.value.offset = lhs.value.offset;
    all.conjuncts.push_back(std::move(lhs));
    while (peek().text == "&") {
      ++pos_;
      all.conjuncts.push_back(unary(depth));
    }
    all.value.f = nullptr;
    return all;
  }
  Node unary(int depth) {
    check_depth(depth);
    Token t = peek();
    if (t.text == "!") {
      ++pos_;
      Node operand = unary(depth + 1);
      return leaf(f_not(boolean(operand, t)), t.offset);
    }
    if (t.text == "[]" || t.text == "[]<>") {
      ++pos_;
      Node operand = unary(depth + 1);
      Node n = leaf(boolean(operand, t), t.offset);
      n.value.temporal = t.text == "[]" ? Temporal::Always : Temporal::AlwaysEventually;
      return n;
    }
    if (t.text == "(") {
      ++pos_;
      Node inner = expression(depth + 1);
      expect(")");
      // A parenthesized Boolean conjunction is one requirement; only a group holding temporal
      // conjuncts (the LTLSPEC's own parentheses) is split into parts.
      if (!inner.conjuncts.empty() && !has_temporal(inner)) return leaf(boolean(inner, t), inner.value.offset);
      return inner;
    }
    if (t.text == "next") {
      ++pos_;
      expect("(");
      Node inner = expression(depth + 1);
      expect(")");
      Formula f = boolean(inner, t);
      if (has_primed(f)) throw error(t, "next(next(...)) is not GR(1)", {});
      return leaf(f_next(f), t.offset);
    }
    ++pos_;
    if (t.text == "TRUE") return leaf(f_true(), t.offset);
    if (t.text == "FALSE") return leaf(f_false(), t.offset);
    if ((t.text.rfind("e.", 0) == 0 || t.text.rfind("s.", 0) == 0) && t.text.size() > 2) {
      std::string name = t.text.substr(2);
      auto var = spec_.find(name);
      Owner owner = t.text[0] == 'e' ? Owner::Env : Owner::Sys;
      if (!var) {
        std::vector<std::string> notes;
        if (auto close = closest_name(name, spec_.names()); !close.empty()) notes.push_back("did you mean '" + close + "'?");
        throw error(t, "'" + name + "' is not declared in the .smv file", notes);
      }
      if (spec_.variables[*var].owner != owner) {
        throw error(t, "'" + name + "' is " + (owner == Owner::Env ? "an output" : "an input"),
                    {std::string("write it ") + (owner == Owner::Env ? "s." : "e.") + name});
      }
      return leaf(f_atom(*var), t.offset);
    }
    throw error(t, t.text == "<end>" ? "unexpected end of the formula" : "unexpected '" + t.text + "'",
                {"expected a proposition (e.x or s.x), TRUE, FALSE, '!', '(' or next(...)"});
  }

  void check_depth(int depth) const {
    if (depth > kMaxDepth) {
      throw error(peek(), "formula nested too deeply",
                  {"more than " + std::to_string(kMaxDepth) + " levels of parentheses, '!' or next"});
    }
  }

  static bool has_temporal(const Node& n) {
    if (n.conjuncts.empty()) return n.value.temporal != Temporal::None;
    for (const Node& c : n.conjuncts)
      if (has_temporal(c)) return true;
    return false;
  }

  static Node leaf(Formula f, std::size_t offset) {
    Node n;
    n.value = {std::move(f), Temporal::None, offset};
    return n;
  }

  // A node used inside a Boolean operation: conjunctions are folded, temporal operators refused.
  Formula boolean(const Node& n, const Token& where) {
    if (!n.conjuncts.empty()) {
      std::vector<Formula> parts;
      for (const Node& c : n.conjuncts) parts.push_back(boolean(c, where));
      return f_and(parts);
    }
    if (n.value.temporal != Temporal::None) {
      throw error(where, "a temporal operator inside a formula",
                  {"GR(1) allows [] and []<> only in front of a whole conjunct"});
    }
    return n.value.f;
  }

  const std::string& text_;
  std::string file_;
  Gr1Spec& spec_;
  std::vector<TextLine> lines_;
  std::vector<std::size_t> line_start_;  // byte offset of each line in text_
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
};

void read_smv(const std::string& text, const std::string& file, Gr1Spec& spec) {
  std::optional<Owner> module;
  for (const TextLine& line : split_lines(text)) {
    std::string t = trim(line.text.substr(0, line.text.find("--")));
    if (t.empty()) continue;
    if (t.rfind("MODULE", 0) == 0) {
      std::string name = trim(t.substr(6));
      module = name == "env" ? std::optional(Owner::Env) : name == "sys" ? std::optional(Owner::Sys) : std::nullopt;
      continue;
    }
    if (!module || t == "VAR") continue;
    std::size_t colon = t.find(':');
    std::string name = colon == std::string::npos ? "" : trim(t.substr(0, colon));
    std::string type = colon == std::string::npos ? "" : trim(t.substr(colon + 1));
    if (!is_identifier(name) || type != "boolean;") {
      std::size_t b = line.text.find_first_not_of(" \t");
      throw InputError(at(file, line, b, t.size()), "expected 'name : boolean;'",
                       {"LTLMoP's skeleton .smv declares Boolean variables only"});
    }
    if (spec.find(name)) throw InputError(at(file, line, offset_of(line.text, name), name.size()), "'" + name + "' is declared twice");
    spec.add_variable(name, *module);
  }
}

}  // namespace

Gr1Spec parse_jtlv(const std::string& smv, const std::string& smv_file, const std::string& ltl,
                   const std::string& ltl_file) {
  Gr1Spec spec;
  read_smv(smv, smv_file, spec);
  LtlReader(ltl, ltl_file, spec).read();
  check_parts(spec);
  return spec;
}

Gr1Spec read_jtlv_files(const std::string& base) {
  return parse_jtlv(read_text_file(base + ".smv"), base + ".smv", read_text_file(base + ".ltl"), base + ".ltl");
}

}  // namespace mnemo::ltlmop
