// What mnemo does with each of LTLMoP's CompileOptions, said at the option's line: no option is
// ignored in silence.
//
// LTLMoP's options (its project file's CompileOptions; specCompiler.py reads them):
//   parser, decompose                      honoured (english/compile.hpp, english/regions.hpp);
//   use_region_bit_encoding                honoured: True the regions on bits, False one proposition
//                                          per region (ltlmop/region_encoding.hpp);
//   convexify                              honoured: True cuts every non-convex piece into convex ones
//                                          (decompose/convex_pieces.hpp);
//   fastslow                               honoured: True compiles the task with actions and moves
//                                          that take time, their completion sensed
//                                          (english/fast_slow.hpp, Raman, Piterman and Kress-Gazit,
//                                          ICRA 2013);
//   synthesizer, symbolic                  a note: accepted, mnemo has one GR(1) solver (BuDDy) and
//                                          chooses symbolic controllers on the command line;
//   anything else                          a warning, with the closest known option.
// A value that is not True/False for a Boolean option is a warning, and the default is kept.
// Warnings never stop the compiler (they change no exit code); errors stay InputErrors.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "diag/diagnostic.hpp"
#include "ltlmop/spec_file.hpp"

namespace mnemo::english {

// The file's options that LTLMoP knows.
const std::vector<std::string>& known_compile_options();

// Warnings and notes for the file's CompileOptions, in file order (by line).
std::vector<Diagnostic> option_warnings(const ltlmop::SpecFile& file);

// A Boolean option's value as LTLMoP writes it (True/False, also true/false/1/0); nullopt for
// anything else.
std::optional<bool> option_flag(const std::string& value);

// The file's `use_region_bit_encoding:` (LTLMoP's default True; a value that is no flag keeps it).
bool region_bit_encoding_option(const ltlmop::SpecFile& file);
// The file's `convexify:` (LTLMoP's default False).
bool convexify_option(const ltlmop::SpecFile& file);
// The file's `fastslow:` (LTLMoP's default False).
bool fast_slow_option(const ltlmop::SpecFile& file);

}  // namespace mnemo::english
