// Reads LTLMoP's .smv/.ltl pair back (see jtlv.hpp).
#include "ltlmop/jtlv.hpp"

#include <optional>

#include "io/text_file.hpp"
#include "ltlmop/lines.hpp"
#include "ltlmop/ltl_syntax.hpp"

namespace mnemo::ltlmop {

namespace {

const LtlDialect kJtlv{true, true, "JTLV formulas use ! & | -> <-> [] []<> next( ) TRUE FALSE and e.x / s.x",
                       "expected a proposition (e.x or s.x), TRUE, FALSE, '!', '(' or next(...)"};

// The two LTLSPEC blocks of the .ltl over the shared grammar (ltlmop/ltl_syntax.hpp): each
// top-level conjunct sorted into the part its temporal prefix says, names resolved in the .smv's.
class LtlReader {
 public:
  LtlReader(const std::string& text, const std::string& file, Gr1Spec& spec)
      : file_(file), spec_(spec), lines_(split_lines(text)), line_start_(line_starts(text)),
        parser_(text, [this](std::size_t offset, std::size_t length) { return location(offset, length); }, kJtlv) {}

  void read() {
    int blocks = 0;
    while (parser_.peek().text == "LTLSPEC") {
      parser_.skip();
      if (blocks >= 2) parser_.fail(parser_.peek(), "a third LTLSPEC", {"JTLV's input has the assumptions, then the guarantees"});
      conjuncts(blocks == 0 ? Owner::Env : Owner::Sys);
      parser_.expect(";");
      ++blocks;
    }
    if (!parser_.peek().text.empty()) parser_.fail(parser_.peek(), "expected 'LTLSPEC'");
    if (blocks != 2) parser_.fail(parser_.peek(), "expected two LTLSPEC blocks (assumptions, then guarantees)");
  }

 private:
  static std::vector<std::size_t> line_starts(const std::string& text) {
    std::vector<std::size_t> out{0};
    for (std::size_t i = 0; i < text.size(); ++i)
      if (text[i] == '\n') out.push_back(i + 1);
    return out;
  }

  SourceLocation location(std::size_t offset, std::size_t length) const {
    if (lines_.empty()) return SourceLocation::whole_file(file_);
    std::size_t i = 0;
    while (i + 1 < lines_.size() && i + 1 < line_start_.size() && line_start_[i + 1] <= offset) ++i;
    return at(file_, lines_[i], std::min(offset - line_start_[i], lines_[i].text.size()), length);
  }

  // A conjunct holding [] somewhere in its conjunction (the LTLSPEC's own parentheses) is split; a
  // parenthesized Boolean conjunction is one requirement.
  static bool has_temporal(const LtlNode& n) {
    if (n.kind == LtlNode::Always || n.kind == LtlNode::Eventually) return true;
    if (n.kind != LtlNode::And) return false;
    for (const LtlNode& k : n.kids)
      if (has_temporal(k)) return true;
    return false;
  }

  void conjuncts(Owner owner) {
    const LtlNode tree = parser_.formula();
    std::vector<const LtlNode*> parts;
    flatten_and(tree, parts, [](const LtlNode& n) { return n.grouped && !has_temporal(n); });
    for (const LtlNode* p : parts) {
      Part part = owner == Owner::Env ? Part::EnvInit : Part::SysInit;
      const LtlNode* body = p;
      if (p->kind == LtlNode::Always && p->kids[0].kind == LtlNode::Eventually) {
        part = owner == Owner::Env ? Part::EnvLiveness : Part::SysLiveness;
        body = &p->kids[0].kids[0];
      } else if (p->kind == LtlNode::Always) {
        part = owner == Owner::Env ? Part::EnvTrans : Part::SysTrans;
        body = &p->kids[0];
      }
      Formula f = boolean(*body);
      if (f->op == Op::True) continue;  // LTLMoP's TRUE & [](TRUE) & []<>(TRUE)
      spec_[part].push_back({f, location(ltl_start(*p), 1), -1});
    }
  }

  // A formula under no temporal operator; a conjunction's chain is folded into one f_and.
  Formula boolean(const LtlNode& n) {
    switch (n.kind) {
      case LtlNode::True: return f_true();
      case LtlNode::False: return f_false();
      case LtlNode::Atom: return atom(n);
      case LtlNode::Not: return f_not(boolean(n.kids[0]));
      case LtlNode::And: {
        std::vector<const LtlNode*> parts;
        flatten_and(n, parts);
        std::vector<Formula> fs;
        for (const LtlNode* c : parts) fs.push_back(boolean(*c));
        return f_and(fs);
      }
      case LtlNode::Or: return f_or(boolean(n.kids[0]), boolean(n.kids[1]));
      case LtlNode::Implies: return f_implies(boolean(n.kids[0]), boolean(n.kids[1]));
      case LtlNode::Iff: return f_iff(boolean(n.kids[0]), boolean(n.kids[1]));
      case LtlNode::Next: {
        Formula f = boolean(n.kids[0]);
        if (has_primed(f)) parser_.fail(n.offset, n.length, "next(next(...)) is not GR(1)");
        return f_next(f);
      }
      case LtlNode::Always:
      case LtlNode::Eventually: break;
    }
    parser_.fail(n.offset, n.length, "a temporal operator inside a formula",
                 {"GR(1) allows [] and []<> only in front of a whole conjunct"});
  }

  Formula atom(const LtlNode& n) {
    const std::string& t = n.name;
    if ((t.rfind("e.", 0) != 0 && t.rfind("s.", 0) != 0) || t.size() <= 2)
      parser_.fail(n.offset, n.length, "unexpected '" + t + "'", {kJtlv.operand_note});
    const std::string name = t.substr(2);
    const auto var = spec_.find(name);
    const Owner owner = t[0] == 'e' ? Owner::Env : Owner::Sys;
    if (!var) {
      std::vector<std::string> notes;
      if (auto close = closest_name(name, spec_.names()); !close.empty()) notes.push_back("did you mean '" + close + "'?");
      parser_.fail(n.offset, n.length, "'" + name + "' is not declared in the .smv file", notes);
    }
    if (spec_.variables[*var].owner != owner)
      parser_.fail(n.offset, n.length, "'" + name + "' is " + (owner == Owner::Env ? "an output" : "an input"),
                   {std::string("write it ") + (owner == Owner::Env ? "s." : "e.") + name});
    return f_atom(*var);
  }

  std::string file_;
  Gr1Spec& spec_;
  std::vector<TextLine> lines_;
  std::vector<std::size_t> line_start_;  // byte offset of each line in the text
  LtlParser parser_;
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
