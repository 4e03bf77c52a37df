// LTLMoP's input pair for the JTLV GR(1) synthesizer: a skeleton `.smv` declaring the variables and
// an `.ltl` holding the formula.
//
// As LTLMoP's createJTLVinput.py writes them: the .smv has `MODULE env` (inputs) and `MODULE sys`
// (outputs), each `name : boolean;`; the .ltl has two specifications,
//   LTLSPEC -- Assumptions ( TRUE & [](TRUE) & []<>(TRUE) & env_init & [](env_trans) & []<>(...) );
//   LTLSPEC -- Guarantees  ( TRUE & [](TRUE) & []<>(TRUE) & sys_init & [](sys_trans) & []<>(...) );
// with propositions written `e.x` / `s.x`, next-state atoms `next(e.x)`, and `! & | -> <->`
// (xor is written as !(a <-> b): JTLV's grammar has no xor). Every binary operation is
// parenthesized, so no precedence is relied on. The reader (over the grammar of ltlmop/ltl_syntax.hpp)
// accepts what the writer writes and what LTLMoP writes, and sorts each top-level conjunct into the
// part its temporal prefix says.
#pragma once

#include <string>

#include "gr1/spec.hpp"

namespace mnemo::ltlmop {

struct JtlvInput {
  std::string smv;
  std::string ltl;
};

// Throws InputError when a proposition's name is not a JTLV identifier.
JtlvInput write_jtlv(const Gr1Spec& spec);
// Writes `base.smv` and `base.ltl`.
void write_jtlv_files(const Gr1Spec& spec, const std::string& base);

// Reads the pair back; the file names are used in diagnostics. Constant TRUE conjuncts (LTLMoP's
// `TRUE & [](TRUE) & []<>(TRUE)` preamble) are dropped. Throws InputError (file:line:column).
Gr1Spec parse_jtlv(const std::string& smv, const std::string& smv_file, const std::string& ltl,
                   const std::string& ltl_file);
Gr1Spec read_jtlv_files(const std::string& base);

}  // namespace mnemo::ltlmop
