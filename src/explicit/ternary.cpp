#include "explicit/ternary.hpp"

#include <utility>

namespace mnemo {

namespace {

Truth t_not(Truth a) {
  if (a == Truth::Unknown) return a;
  return a == Truth::True ? Truth::False : Truth::True;
}

Truth t_and(Truth a, Truth b) {
  if (a == Truth::False || b == Truth::False) return Truth::False;
  if (a == Truth::True && b == Truth::True) return Truth::True;
  return Truth::Unknown;
}

Truth t_or(Truth a, Truth b) { return t_not(t_and(t_not(a), t_not(b))); }

Truth t_xor(Truth a, Truth b) {
  if (a == Truth::Unknown || b == Truth::Unknown) return Truth::Unknown;
  return a != b ? Truth::True : Truth::False;
}

}  // namespace

TernaryFormula::TernaryFormula(const Formula& f) : steps_(flatten(f)), value_(steps_.size()) {}

Formula fix_current(const Formula& f, const std::vector<bool>& current) {
  const std::vector<FormulaStep> steps = flatten(f);
  std::vector<Formula> image(steps.size());
  auto of = [&](int k) { return image[static_cast<std::size_t>(k)]; };
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const FormulaStep& n = steps[i];
    Formula r;
    switch (n.op) {
      case Op::False: r = f_false(); break;
      case Op::True: r = f_true(); break;
      case Op::Atom: r = n.primed ? f_atom(n.var, true) : f_const(current[static_cast<std::size_t>(n.var)]); break;
      case Op::Not: r = f_not(of(n.lhs)); break;
      case Op::And: r = f_and(of(n.lhs), of(n.rhs)); break;
      case Op::Or: r = f_or(of(n.lhs), of(n.rhs)); break;
      case Op::Xor: r = f_xor(of(n.lhs), of(n.rhs)); break;
      case Op::Implies: r = f_implies(of(n.lhs), of(n.rhs)); break;
      case Op::Iff: r = f_iff(of(n.lhs), of(n.rhs)); break;
    }
    image[i] = std::move(r);
  }
  return image.back();
}

Truth TernaryFormula::operator()(const PartialValuation& current, const PartialValuation& next) const {
  auto v = [&](int k) { return value_[static_cast<std::size_t>(k)]; };
  for (std::size_t i = 0; i < steps_.size(); ++i) {
    const FormulaStep& s = steps_[i];
    Truth r = Truth::Unknown;
    switch (s.op) {
      case Op::False: r = Truth::False; break;
      case Op::True: r = Truth::True; break;
      case Op::Atom: r = (s.primed ? next : current)[static_cast<std::size_t>(s.var)]; break;
      case Op::Not: r = t_not(v(s.lhs)); break;
      case Op::And: r = t_and(v(s.lhs), v(s.rhs)); break;
      case Op::Or: r = t_or(v(s.lhs), v(s.rhs)); break;
      case Op::Xor: r = t_xor(v(s.lhs), v(s.rhs)); break;
      case Op::Implies: r = t_or(t_not(v(s.lhs)), v(s.rhs)); break;
      case Op::Iff: r = t_not(t_xor(v(s.lhs), v(s.rhs))); break;
    }
    value_[i] = r;
  }
  return value_.back();
}

}  // namespace mnemo
