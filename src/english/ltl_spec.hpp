// LTLMoP's `parser: ltl`: the Spec section written in LTL rather than English.
//
// As LTLMoP's specCompiler._writeLTLFile does for the "ltl" parser: `#` comments are removed, the
// text is split at the first line of dashes (`----`) into the environment's part (above) and the
// robot's part (below), and every non-empty line is one subformula, the subformulas of a part being
// conjoined. Formulas use JTLV's syntax as LTLMoP writes it (the grammar ltlmop/ltl_syntax.hpp,
// which the .ltl reader of ltlmop/jtlv.hpp shares):
//   []  <>  next(...)  !  &  |  ->  <->  TRUE  FALSE  ( )
// with propositions written `e.sensor`, `s.action`, `s.custom`, `s.region` (or bare, without the
// prefix) and the region bits by name (`s.bit0`). A region name means its pieces on the decomposed
// map (english/regions.hpp), as LTLMoP substitutes `s.r` by `(s.p1 | s.p2)`; the region topology is
// added by the compiler as for the English grammars.
//
// Each top-level conjunct of a line is sorted into GR(1)'s parts by its shape (Bloem et al., "Synthesis
// of Reactive(1) Designs", JCSS 2012): a state formula is initial, `[] phi` with phi a formula of
// the current and next state (next(...) not nested) a safety, `[]<> phi` with phi a state formula a
// liveness. Anything else (`<>` alone, `[]` nested inside a formula, next(next(...))) is a located
// error, as is a robot proposition read in the environment's initial condition or in the next state
// of an environment safety (the environment cannot see the robot's move).
#pragma once

#include <string>
#include <vector>

#include "diag/diagnostic.hpp"
#include "english/vocabulary.hpp"
#include "gr1/spec.hpp"
#include "ltlmop/spec_file.hpp"

namespace mnemo::english {

struct LtlConjunct {
  Part part;
  Formula formula;  // atoms: Vocabulary indices, then bits (index propositions().size() + i)
};

struct LtlLine {
  SourceLocation where;  // the whole formula on its line
  std::string text;      // the formula as written (no comment)
  std::vector<LtlConjunct> conjuncts;
};

// `bits`: the names of the region bits (system propositions a formula may name directly).
// Throws InputError at file:line:column for a syntax error, an unknown or misprefixed name, or a
// formula outside GR(1).
std::vector<LtlLine> read_ltl_spec(const std::vector<ltlmop::SpecLine>& lines, const std::string& file,
                                   const Vocabulary& vocabulary, const std::vector<std::string>& bits);

}  // namespace mnemo::english
