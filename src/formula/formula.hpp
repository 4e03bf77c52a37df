// Formulas over the propositions of a GR(1) specification.
//
// A Formula is an immutable Boolean formula whose atoms are propositions, each read in the current
// state (`x`) or the next one (`x'`, LTL's X applied to an atom). Every GR(1) requirement is such a
// formula under an implicit G or GF (see gr1/spec.hpp); so LTL's temporal operators never appear here.
// Formulas are shared DAGs: slugs' `$`/`?` buffers and the compiler reuse subformulas, and every
// traversal (printing, BDD building, evaluation) memoizes on the node, so sharing stays cheap.
//
// Atoms name a proposition by its index in the specification's variable table (Gr1Spec::variables).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace mnemo {

enum class Op { False, True, Atom, Not, And, Or, Xor, Implies, Iff };

struct FormulaNode;
using Formula = std::shared_ptr<const FormulaNode>;

struct FormulaNode {
  Op op = Op::False;
  int var = -1;         // Atom: index into the variable table
  bool primed = false;  // Atom: read in the next state
  Formula lhs, rhs;     // Not uses lhs only
};

Formula f_false();
Formula f_true();
Formula f_const(bool value);
Formula f_atom(int var, bool primed = false);
Formula f_not(Formula a);
Formula f_and(Formula a, Formula b);
Formula f_or(Formula a, Formula b);
Formula f_xor(Formula a, Formula b);
Formula f_implies(Formula a, Formula b);
Formula f_iff(Formula a, Formula b);
// n-ary helpers: the empty conjunction is true, the empty disjunction false.
Formula f_and(const std::vector<Formula>& parts);
Formula f_or(const std::vector<Formula>& parts);

// X f: every atom read in the next state. Throws std::invalid_argument if f already has a primed atom
// (GR(1) has no X X).
Formula f_next(const Formula& f);

bool has_primed(const Formula& f);
bool has_unprimed(const Formula& f);
// The leaves of f's top-level tree of conjunctions, left to right (f itself when it is no And).
std::vector<Formula> top_level_conjuncts(const Formula& f);
// Calls visit(var, primed) once for each distinct atom of f.
void for_each_atom(const Formula& f, const std::function<void(int, bool)>& visit);

// Truth value; current[v] and next[v] give variable v in this and the next state.
bool evaluate(const Formula& f, const std::vector<bool>& current, const std::vector<bool>& next);

// Readable infix text, e.g. "(a & !b') -> c", with names from `names`.
std::string to_infix(const Formula& f, const std::vector<std::string>& names);
// slugs' prefix notation ("| ! a b'"); shared subformulas are written out as they are (no `$`).
std::string to_prefix(const Formula& f, const std::vector<std::string>& names);

}  // namespace mnemo

namespace mnemo {

// One node of a formula flattened into a straight-line program: its operands are earlier steps.
struct FormulaStep {
  Op op;
  int var;
  bool primed;
  int lhs, rhs;  // indices of earlier steps, -1 where the node has none
};

// The distinct nodes of f's DAG, each after its operands (the last step is f itself). Iterative:
// slugs' buffers nest deeper than the call stack would allow. Linear in the DAG's size.
std::vector<FormulaStep> flatten(const Formula& f);

// A formula flattened once into a straight-line program, for evaluating it many times (the explicit
// solver and the verifier evaluate every requirement on every state pair).
class CompiledFormula {
 public:
  explicit CompiledFormula(const Formula& f);
  bool operator()(const std::vector<bool>& current, const std::vector<bool>& next) const;

 private:
  std::vector<FormulaStep> steps_;
  mutable std::vector<char> value_;
};

}  // namespace mnemo
