#include "formula/formula.hpp"

#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

namespace mnemo {

namespace {

Formula make(Op op, Formula a = nullptr, Formula b = nullptr) {
  auto n = std::make_shared<FormulaNode>();
  n->op = op;
  n->lhs = std::move(a);
  n->rhs = std::move(b);
  return n;
}

bool is_const(const Formula& f, bool value) {
  return f->op == (value ? Op::True : Op::False);
}

// Post-order over the distinct nodes of the DAG, iteratively (slugs' buffers nest deeply).
template <class Visit>
void post_order(const Formula& root, Visit&& visit) {
  std::unordered_set<const FormulaNode*> done;
  std::vector<std::pair<const FormulaNode*, bool>> stack{{root.get(), false}};
  while (!stack.empty()) {
    auto [n, expanded] = stack.back();
    stack.pop_back();
    if (done.count(n)) continue;
    if (expanded) {
      done.insert(n);
      visit(n);
      continue;
    }
    stack.push_back({n, true});
    if (n->rhs) stack.push_back({n->rhs.get(), false});
    if (n->lhs) stack.push_back({n->lhs.get(), false});
  }
}

}  // namespace

Formula f_false() {
  static const Formula f = make(Op::False);
  return f;
}
Formula f_true() {
  static const Formula t = make(Op::True);
  return t;
}
Formula f_const(bool value) { return value ? f_true() : f_false(); }

Formula f_atom(int var, bool primed) {
  auto n = std::make_shared<FormulaNode>();
  n->op = Op::Atom;
  n->var = var;
  n->primed = primed;
  return n;
}

Formula f_not(Formula a) {
  if (is_const(a, true)) return f_false();
  if (is_const(a, false)) return f_true();
  if (a->op == Op::Not) return a->lhs;
  return make(Op::Not, std::move(a));
}

Formula f_and(Formula a, Formula b) {
  if (is_const(a, false) || is_const(b, false)) return f_false();
  if (is_const(a, true)) return b;
  if (is_const(b, true)) return a;
  return make(Op::And, std::move(a), std::move(b));
}

Formula f_or(Formula a, Formula b) {
  if (is_const(a, true) || is_const(b, true)) return f_true();
  if (is_const(a, false)) return b;
  if (is_const(b, false)) return a;
  return make(Op::Or, std::move(a), std::move(b));
}

Formula f_xor(Formula a, Formula b) {
  if (is_const(a, false)) return b;
  if (is_const(b, false)) return a;
  if (is_const(a, true)) return f_not(std::move(b));
  if (is_const(b, true)) return f_not(std::move(a));
  return make(Op::Xor, std::move(a), std::move(b));
}

Formula f_implies(Formula a, Formula b) {
  if (is_const(a, false) || is_const(b, true)) return f_true();
  if (is_const(a, true)) return b;
  if (is_const(b, false)) return f_not(std::move(a));
  return make(Op::Implies, std::move(a), std::move(b));
}

Formula f_iff(Formula a, Formula b) {
  if (is_const(a, true)) return b;
  if (is_const(b, true)) return a;
  if (is_const(a, false)) return f_not(std::move(b));
  if (is_const(b, false)) return f_not(std::move(a));
  return make(Op::Iff, std::move(a), std::move(b));
}

Formula f_and(const std::vector<Formula>& parts) {
  Formula r = f_true();
  for (const Formula& p : parts) r = f_and(r, p);
  return r;
}

Formula f_or(const std::vector<Formula>& parts) {
  Formula r = f_false();
  for (const Formula& p : parts) r = f_or(r, p);
  return r;
}

Formula f_next(const Formula& f) {
  std::unordered_map<const FormulaNode*, Formula> image;
  post_order(f, [&](const FormulaNode* n) {
    Formula r;
    switch (n->op) {
      case Op::False: r = f_false(); break;
      case Op::True: r = f_true(); break;
      case Op::Atom:
        if (n->primed) throw std::invalid_argument("next of a formula that already reads the next state");
        r = f_atom(n->var, true);
        break;
      case Op::Not: r = f_not(image.at(n->lhs.get())); break;
      default: r = make(n->op, image.at(n->lhs.get()), image.at(n->rhs.get())); break;
    }
    image[n] = r;
  });
  return image.at(f.get());
}

std::vector<Formula> top_level_conjuncts(const Formula& f) {
  std::vector<Formula> out;
  std::vector<const Formula*> stack{&f};
  while (!stack.empty()) {
    const Formula& g = *stack.back();
    stack.pop_back();
    if (g->op == Op::And) {
      stack.push_back(&g->rhs);
      stack.push_back(&g->lhs);
    } else {
      out.push_back(g);
    }
  }
  return out;
}

void for_each_atom(const Formula& f, const std::function<void(int, bool)>& visit) {
  std::unordered_set<long long> seen;
  post_order(f, [&](const FormulaNode* n) {
    if (n->op != Op::Atom) return;
    long long key = 2LL * n->var + (n->primed ? 1 : 0);
    if (seen.insert(key).second) visit(n->var, n->primed);
  });
}

bool has_primed(const Formula& f) {
  bool found = false;
  for_each_atom(f, [&](int, bool primed) { found = found || primed; });
  return found;
}

bool has_unprimed(const Formula& f) {
  bool found = false;
  for_each_atom(f, [&](int, bool primed) { found = found || !primed; });
  return found;
}

std::vector<FormulaStep> flatten(const Formula& f) {
  std::vector<FormulaStep> steps;
  std::unordered_map<const FormulaNode*, int> index;
  post_order(f, [&](const FormulaNode* n) {
    FormulaStep s{n->op, n->var, n->primed, -1, -1};
    if (n->lhs) s.lhs = index.at(n->lhs.get());
    if (n->rhs) s.rhs = index.at(n->rhs.get());
    index[n] = static_cast<int>(steps.size());
    steps.push_back(s);
  });
  return steps;
}

CompiledFormula::CompiledFormula(const Formula& f) : steps_(flatten(f)), value_(steps_.size()) {}

bool CompiledFormula::operator()(const std::vector<bool>& current, const std::vector<bool>& next) const {
  for (std::size_t i = 0; i < steps_.size(); ++i) {
    const FormulaStep& s = steps_[i];
    auto v = [&](int k) { return value_[static_cast<std::size_t>(k)] != 0; };
    bool r = false;
    switch (s.op) {
      case Op::False: r = false; break;
      case Op::True: r = true; break;
      case Op::Atom: r = s.primed ? next[static_cast<std::size_t>(s.var)] : current[static_cast<std::size_t>(s.var)]; break;
      case Op::Not: r = !v(s.lhs); break;
      case Op::And: r = v(s.lhs) && v(s.rhs); break;
      case Op::Or: r = v(s.lhs) || v(s.rhs); break;
      case Op::Xor: r = v(s.lhs) != v(s.rhs); break;
      case Op::Implies: r = !v(s.lhs) || v(s.rhs); break;
      case Op::Iff: r = v(s.lhs) == v(s.rhs); break;
    }
    value_[i] = r ? 1 : 0;
  }
  return value_.back() != 0;
}

bool evaluate(const Formula& f, const std::vector<bool>& current, const std::vector<bool>& next) {
  return CompiledFormula(f)(current, next);
}

namespace {

int precedence(Op op) {
  switch (op) {
    case Op::Iff: return 1;
    case Op::Implies: return 2;
    case Op::Or: return 3;
    case Op::Xor: return 4;
    case Op::And: return 5;
    case Op::Not: return 6;
    default: return 7;
  }
}

const char* infix_symbol(Op op) {
  switch (op) {
    case Op::And: return " & ";
    case Op::Or: return " | ";
    case Op::Xor: return " ^ ";
    case Op::Implies: return " -> ";
    case Op::Iff: return " <-> ";
    default: return "?";
  }
}

void infix(const FormulaNode* n, const std::vector<std::string>& names, std::string& out) {
  auto child = [&](const FormulaNode* c, bool right) {
    int pc = precedence(c->op), pn = precedence(n->op);
    // Same-precedence children get parentheses except for associative & and |, read left to right.
    bool paren = pc < pn || (pc == pn && (right || n->op == Op::Implies || n->op == Op::Iff) &&
                             !(n->op == Op::And || n->op == Op::Or));
    if (paren) out += '(';
    infix(c, names, out);
    if (paren) out += ')';
  };
  switch (n->op) {
    case Op::False: out += "false"; break;
    case Op::True: out += "true"; break;
    case Op::Atom:
      out += names.at(static_cast<std::size_t>(n->var));
      if (n->primed) out += '\'';
      break;
    case Op::Not:
      out += '!';
      child(n->lhs.get(), false);
      break;
    default:
      child(n->lhs.get(), false);
      out += infix_symbol(n->op);
      child(n->rhs.get(), true);
      break;
  }
}

void prefix(const FormulaNode* n, const std::vector<std::string>& names, std::string& out) {
  switch (n->op) {
    case Op::False: out += '0'; return;
    case Op::True: out += '1'; return;
    case Op::Atom:
      out += names.at(static_cast<std::size_t>(n->var));
      if (n->primed) out += '\'';
      return;
    case Op::Not: out += "! "; prefix(n->lhs.get(), names, out); return;
    case Op::And: out += "& "; break;
    case Op::Or: out += "| "; break;
    case Op::Xor: out += "^ "; break;
    case Op::Implies: out += "| ! "; break;  // a -> b  is  !a | b
    case Op::Iff: out += "! ^ "; break;      // a <-> b is !(a ^ b)
  }
  prefix(n->lhs.get(), names, out);
  out += ' ';
  prefix(n->rhs.get(), names, out);
}

}  // namespace

std::string to_infix(const Formula& f, const std::vector<std::string>& names) {
  std::string out;
  infix(f.get(), names, out);
  return out;
}

std::string to_prefix(const Formula& f, const std::vector<std::string>& names) {
  std::string out;
  prefix(f.get(), names, out);
  return out;
}

}  // namespace mnemo
