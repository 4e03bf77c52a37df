#include "formula/substitution.hpp"

namespace mnemo {

Formula AtomSubstitution::operator()(const Formula& f) {
  auto it = memo_.find(f.get());
  if (it != memo_.end()) return it->second;
  Formula out;
  switch (f->op) {
    case Op::False:
    case Op::True: out = f; break;
    case Op::Atom: out = atom_(f->var, f->primed); break;
    case Op::Not: out = f_not((*this)(f->lhs)); break;
    case Op::And: out = f_and((*this)(f->lhs), (*this)(f->rhs)); break;
    case Op::Or: out = f_or((*this)(f->lhs), (*this)(f->rhs)); break;
    case Op::Xor: out = f_xor((*this)(f->lhs), (*this)(f->rhs)); break;
    case Op::Implies: out = f_implies((*this)(f->lhs), (*this)(f->rhs)); break;
    case Op::Iff: out = f_iff((*this)(f->lhs), (*this)(f->rhs)); break;
  }
  memo_.emplace(f.get(), out);
  return out;
}

}  // namespace mnemo
