#include "gr1/spec.hpp"

#include <stdexcept>
#include <unordered_map>

namespace mnemo {

const char* section_name(Part p) {
  switch (p) {
    case Part::EnvInit: return "ENV_INIT";
    case Part::SysInit: return "SYS_INIT";
    case Part::EnvTrans: return "ENV_TRANS";
    case Part::SysTrans: return "SYS_TRANS";
    case Part::EnvLiveness: return "ENV_LIVENESS";
    case Part::SysLiveness: return "SYS_LIVENESS";
  }
  return "?";
}

bool part_allows(Part p, Owner owner, bool primed) {
  switch (p) {
    case Part::EnvInit: return owner == Owner::Env && !primed;
    case Part::SysInit: return !primed;
    case Part::EnvTrans: return !primed || owner == Owner::Env;
    case Part::SysTrans:
    case Part::EnvLiveness:
    case Part::SysLiveness: return true;
  }
  return false;
}

std::vector<int> Gr1Spec::inputs() const {
  std::vector<int> r;
  for (int i = 0; i < num_vars(); ++i)
    if (variables[static_cast<std::size_t>(i)].owner == Owner::Env) r.push_back(i);
  return r;
}

std::vector<int> Gr1Spec::outputs() const {
  std::vector<int> r;
  for (int i = 0; i < num_vars(); ++i)
    if (variables[static_cast<std::size_t>(i)].owner == Owner::Sys) r.push_back(i);
  return r;
}

std::vector<std::string> Gr1Spec::names() const {
  std::vector<std::string> r;
  r.reserve(variables.size());
  for (const Variable& v : variables) r.push_back(v.name);
  return r;
}

std::optional<int> Gr1Spec::find(const std::string& name) const {
  for (int i = 0; i < num_vars(); ++i)
    if (variables[static_cast<std::size_t>(i)].name == name) return i;
  return std::nullopt;
}

namespace {

Formula renumber(const Formula& f, int from, std::unordered_map<const FormulaNode*, Formula>& memo) {
  auto it = memo.find(f.get());
  if (it != memo.end()) return it->second;
  Formula r;
  switch (f->op) {
    case Op::False:
    case Op::True: r = f; break;
    case Op::Atom: r = f->var >= from ? f_atom(f->var + 1, f->primed) : f; break;
    case Op::Not: r = f_not(renumber(f->lhs, from, memo)); break;
    case Op::And: r = f_and(renumber(f->lhs, from, memo), renumber(f->rhs, from, memo)); break;
    case Op::Or: r = f_or(renumber(f->lhs, from, memo), renumber(f->rhs, from, memo)); break;
    case Op::Xor: r = f_xor(renumber(f->lhs, from, memo), renumber(f->rhs, from, memo)); break;
    case Op::Implies: r = f_implies(renumber(f->lhs, from, memo), renumber(f->rhs, from, memo)); break;
    case Op::Iff: r = f_iff(renumber(f->lhs, from, memo), renumber(f->rhs, from, memo)); break;
  }
  memo[f.get()] = r;
  return r;
}

}  // namespace

int Gr1Spec::add_variable(const std::string& name, Owner owner) {
  if (find(name)) throw std::invalid_argument("duplicate variable " + name);
  if (owner == Owner::Sys) {
    variables.push_back({name, owner});
    return num_vars() - 1;
  }
  int at = static_cast<int>(inputs().size());
  if (at != num_vars()) {
    std::unordered_map<const FormulaNode*, Formula> memo;
    for (auto& part : parts)
      for (Requirement& r : part) r.formula = renumber(r.formula, at, memo);
    for (MoveCost& c : move_costs) c.transition = renumber(c.transition, at, memo);
  }
  variables.insert(variables.begin() + at, Variable{name, owner});
  return at;
}

Formula Gr1Spec::conjunction(Part p) const {
  Formula r = f_true();
  for (const Requirement& q : (*this)[p]) r = f_and(r, q.formula);
  return r;
}

std::vector<Formula> Gr1Spec::livenesses(Part p) const {
  std::vector<Formula> r;
  for (const Requirement& q : (*this)[p]) r.push_back(q.formula);
  if (r.empty()) r.push_back(f_true());
  return r;
}

void check_parts(const Gr1Spec& spec) {
  for (Part p : kAllParts) {
    for (const Requirement& r : spec[p]) {
      for_each_atom(r.formula, [&](int v, bool primed) {
        const Variable& var = spec.variables.at(static_cast<std::size_t>(v));
        if (part_allows(p, var.owner, primed)) return;
        std::string what = std::string(var.owner == Owner::Env ? "input" : "output") + " '" + var.name + "'";
        throw InputError(r.where,
                         std::string(primed ? "primed " : "") + what + " may not appear in [" +
                             section_name(p) + "]",
                         {std::string("[") + section_name(p) + "] may read " +
                          (p == Part::EnvInit   ? "unprimed inputs only"
                           : p == Part::SysInit ? "unprimed inputs and outputs only"
                                                : "unprimed variables and primed inputs only")});
      });
    }
  }
}

}  // namespace mnemo
