// The compiler from a structured-English task (.spec + .regions) to a GR(1) specification: the one
// entry point the command line uses (layer 3 of 3: files, variables, regions, assembly).
//
//   read the .spec -> cut sentences -> parse (parser.hpp) -> meaning (meaning.hpp, table1.cpp)
//   -> the map cut into pieces by its regions and the sentences' locatives (decompose/, unless the
//      file says `decompose: False`)
//   -> variables: sensors, then actions, customs, memory propositions, then the region bits
//   -> pieces and "stay there" encoded on the bits (LTLMoP's use_region_bit_encoding; with
//      `use_region_bit_encoding: False` one proposition per piece, mutually exclusive), each region
//      name the disjunction of its pieces (english/regions.hpp), topology between pieces, valid
//      codes -> one Gr1Spec whose requirements point back at their sentences
//      (origin = sentence index, where = file:line:column).
// Which grammar: CompileOptions.grammar, else the file's `parser:` option (`memory` = the paper's
// grammar with implicit memory; `ltl` = LTLMoP's LTL, english/ltl_spec.hpp; `structured` or none =
// LTLMoP's English). Every other CompileOption is honoured or warned about (CompiledTask::warnings).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "decompose/decomposition.hpp"
#include "english/ast.hpp"
#include "gr1/spec.hpp"
#include "ltlmop/region_map.hpp"
#include "ltlmop/spec_file.hpp"

namespace mnemo::english {

struct CompileOptions {
  // Not an aggregate: callers write {grammar, stay_there}, and the later members keep their defaults.
  CompileOptions(std::optional<Grammar> g = std::nullopt, bool stay = true) : grammar(g), stay_there(stay) {}
  std::optional<Grammar> grammar;  // overrides the file's parser: option
  bool stay_there = true;          // false: leave out the stays (to show the forgetting)
  // Overrides the file's `use_region_bit_encoding:` (true: bits, false: one proposition per region).
  std::optional<bool> region_bits;
};

struct CompiledRequirement {
  Part part;
  Formula formula;    // over CompiledTask::task_names: regions by name, `stay_there`
  std::size_t index;  // its place in spec[part]
};

struct CompiledSentence {
  int index = 0;
  SourceLocation where;
  std::string text;
  Form form = Form::Plain;
  std::vector<CompiledRequirement> requirements;
};

struct CompiledMemory {
  std::string name;
  std::string remembers;  // in English
  int var = -1;           // in spec
  int sentence = -1;      // the first sentence that needed it
  bool stay = false;      // sensor-triggered (a stay-there condition is added unless disabled)
};

// With `fastslow: True` (english/fast_slow.hpp): the completion propositions, inputs of the spec.
struct CompiledFastSlow {
  SourceLocation where;                                      // the option's line
  std::vector<std::string> region_done;                      // beside the region variables (bits or region_props)
  std::vector<std::pair<std::string, std::string>> action_done;  // (action, its completion)
  bool on() const { return !region_done.empty(); }
};

struct CompiledTask {
  Gr1Spec spec;
  Grammar grammar = Grammar::Structured;
  ltlmop::SpecFile file;
  // The map cut into pieces (decompose/decomposition.hpp): the region bits encode pieces, and
  // decomposition.pieces is the map the controller runs on (simulation, execution model).
  decompose::Decomposition decomposition;
  std::vector<std::string> regions;     // the pieces' labels, in code order
  // With `use_region_bit_encoding: False`, piece k's proposition (a spec variable) at k; empty when
  // the pieces are encoded on the bits bit0 ... (ltlmop/region_encoding.hpp).
  std::vector<std::string> region_props;
  std::vector<std::string> task_names;  // names of the task-level propositions (see CompiledRequirement)
  std::vector<CompiledSentence> sentences;
  std::vector<CompiledMemory> memories;
  CompiledFastSlow fast_slow;
  // What was done with the file's CompileOptions (english/option_warnings.hpp): warnings and notes
  // for the faces to show; they never stop the compilation.
  std::vector<Diagnostic> warnings;
};

// Reads SPEC.spec and the region file it names. Throws InputError (file:line:column) on any error.
CompiledTask compile_task(const std::string& spec_path, const CompileOptions& options = {});
// The same from files already read (the map as drawn: it is decomposed here).
CompiledTask compile_spec(const ltlmop::SpecFile& file, const ltlmop::RegionMap& map,
                          const CompileOptions& options = {});

// The grammar a file asks for (its `parser:` option), unless overridden.
Grammar grammar_of(const ltlmop::SpecFile& file, const CompileOptions& options);

// Words of the task the robot is given, as the paper counts Listing 2 (56 words) against Listing 3
// (139): every sentence except the initial conditions and the environment assumptions.
int count_task_words(const CompiledTask& task);

}  // namespace mnemo::english
