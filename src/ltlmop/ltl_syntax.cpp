#include "ltlmop/ltl_syntax.hpp"

#include <cctype>

namespace mnemo::ltlmop {

namespace {

bool word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.'; }

}  // namespace

LtlParser::LtlParser(std::string text, std::function<SourceLocation(std::size_t, std::size_t)> locate, LtlDialect dialect)
    : text_(std::move(text)), locate_(std::move(locate)), dialect_(std::move(dialect)) {
  tokenize();
}

void LtlParser::fail(std::size_t offset, std::size_t length, const std::string& message, std::vector<std::string> notes) const {
  throw InputError(locate_(offset, std::max<std::size_t>(1, length)), message, std::move(notes));
}

void LtlParser::tokenize() {
  std::size_t i = 0;
  while (i < text_.size()) {
    const char c = text_[i];
    if (std::isspace(static_cast<unsigned char>(c))) { ++i; continue; }
    if (dialect_.dash_comments && text_.compare(i, 2, "--") == 0) {
      while (i < text_.size() && text_[i] != '\n') ++i;
      continue;
    }
    static const char* ops[] = {"<->", "->", "[]", "<>", "(", ")", "!", "&", "|", ";"};
    bool matched = false;
    for (const char* op : ops) {
      const std::string s(op);
      if (s == ";" && !dialect_.semicolons) continue;
      if (text_.compare(i, s.size(), s) == 0) {
        tokens_.push_back({s, i, s.size()});
        i += s.size();
        matched = true;
        break;
      }
    }
    if (matched) continue;
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '_') {
      const std::size_t b = i;
      while (i < text_.size() && word_char(text_[i])) ++i;
      tokens_.push_back({text_.substr(b, i - b), b, i - b});
      continue;
    }
    fail(i, 1, std::string("unexpected character '") + c + "'", {dialect_.characters_note});
  }
  tokens_.push_back({"", text_.size(), 1});
}

void LtlParser::expect(const std::string& what) {
  if (peek().text != what)
    fail(peek(), "expected '" + what + "'" + (peek().text.empty() ? " before the end" : ", found '" + peek().text + "'"));
  ++pos_;
}

void LtlParser::check_depth(int depth) const {
  if (depth > kMaxLtlDepth)
    fail(peek(), "formula nested too deeply",
         {"more than " + std::to_string(kMaxLtlDepth) + " levels of parentheses, '!', [], <> or next"});
}

namespace {

LtlNode node(LtlNode::Kind kind, const LtlToken& t, std::vector<LtlNode> kids = {}) {
  LtlNode n;
  n.kind = kind;
  n.offset = t.offset;
  n.length = t.length;
  n.kids = std::move(kids);
  return n;
}

}  // namespace

LtlNode LtlParser::formula() { return iff(0); }

LtlNode LtlParser::iff(int depth) {
  check_depth(depth);
  LtlNode lhs = implies(depth);
  while (peek().text == "<->") {
    const LtlToken op = tokens_[pos_++];
    lhs = node(LtlNode::Iff, op, {std::move(lhs), implies(depth)});
  }
  return lhs;
}

// Right associative, folded from the right without recursion (chains of thousands stay shallow).
LtlNode LtlParser::implies(int depth) {
  std::vector<LtlNode> operands{disjunction(depth)};
  std::vector<LtlToken> ops;
  while (peek().text == "->") {
    ops.push_back(tokens_[pos_++]);
    operands.push_back(disjunction(depth));
  }
  LtlNode rhs = std::move(operands.back());
  for (std::size_t i = ops.size(); i-- > 0;) rhs = node(LtlNode::Implies, ops[i], {std::move(operands[i]), std::move(rhs)});
  return rhs;
}

LtlNode LtlParser::disjunction(int depth) {
  LtlNode lhs = conjunction(depth);
  while (peek().text == "|") {
    const LtlToken op = tokens_[pos_++];
    lhs = node(LtlNode::Or, op, {std::move(lhs), conjunction(depth)});
  }
  return lhs;
}

LtlNode LtlParser::conjunction(int depth) {
  LtlNode lhs = unary(depth);
  while (peek().text == "&") {
    const LtlToken op = tokens_[pos_++];
    lhs = node(LtlNode::And, op, {std::move(lhs), unary(depth)});
  }
  return lhs;
}

LtlNode LtlParser::unary(int depth) {
  check_depth(depth);
  const LtlToken t = peek();
  if (t.text == "!") {
    ++pos_;
    return node(LtlNode::Not, t, {unary(depth + 1)});
  }
  if (t.text == "[]" || t.text == "<>") {
    ++pos_;
    return node(t.text == "[]" ? LtlNode::Always : LtlNode::Eventually, t, {unary(depth + 1)});
  }
  if (t.text == "(") {
    ++pos_;
    LtlNode inner = iff(depth + 1);
    expect(")");
    inner.grouped = true;
    return inner;
  }
  if (t.text == "next" && tokens_[pos_ + 1].text == "(") {
    pos_ += 2;
    LtlNode inner = iff(depth + 1);
    expect(")");
    return node(LtlNode::Next, t, {std::move(inner)});
  }
  if (t.text.empty()) fail(t, "unexpected end of the formula", {dialect_.operand_note});
  if (!std::isalnum(static_cast<unsigned char>(t.text[0])) && t.text[0] != '_')
    fail(t, "unexpected '" + t.text + "'", {dialect_.operand_note});
  ++pos_;
  if (t.text == "TRUE" || t.text == "true") return node(LtlNode::True, t);
  if (t.text == "FALSE" || t.text == "false") return node(LtlNode::False, t);
  LtlNode atom = node(LtlNode::Atom, t);
  atom.name = t.text;
  return atom;
}

std::size_t ltl_start(const LtlNode& n) {
  const LtlNode* at = &n;
  while (at->kids.size() == 2) at = &at->kids[0];
  return at->offset;
}

void flatten_and(const LtlNode& n, std::vector<const LtlNode*>& out, const std::function<bool(const LtlNode&)>& whole) {
  if (n.kind != LtlNode::And || (whole && whole(n))) {
    out.push_back(&n);
    return;
  }
  for (const LtlNode& k : n.kids) flatten_and(k, out, whole);
}

}  // namespace mnemo::ltlmop
