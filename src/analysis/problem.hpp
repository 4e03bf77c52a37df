// A specification as the user wrote it: its GR(1) requirements and the sentences they came from.
//
// Every diagnosis of an unsynthesizable task speaks of the user's sentences, not of formulas. A
// Problem holds the GR(1) specification whose requirements point at a sentence (Requirement::origin;
// -1 marks background the user did not write: the region topology, valid region codes) and the
// sentences themselves. For a `.slugsin` file each formula line is a sentence; for a `.spec` task
// the English compiler's sentences are, and a memory proposition's formulas carry the sentence that
// made them, so they come and go with it.
#pragma once

#include <string>
#include <vector>

#include "diag/diagnostic.hpp"
#include "english/compile.hpp"
#include "gr1/spec.hpp"

namespace mnemo::analysis {

struct UserSentence {
  SourceLocation where;  // file:line:column of the sentence
  std::string text;      // as written
};

struct Problem {
  Gr1Spec spec;
  std::vector<UserSentence> sentences;
  InitSemantics semantics = InitSemantics::Standard;
  // For LTLMoP tasks: the region names in code order and the variables that say the region, so
  // that a play is told in places rather than bits: the bits (bit0 the most significant) or, with
  // `use_region_bit_encoding: False` (one_per_region), region i's proposition at i. Empty for .slugsin.
  std::vector<std::string> regions;
  std::vector<int> region_bits;
  // For LTLMoP tasks: each name of the map (its regions in file order, then the locatives, then
  // `others`) with the region codes of its pieces (decompose/decomposition.hpp), so that findings
  // speak of the user's regions rather than of pieces.
  struct RegionName {
    std::string name;  // for people: "kitchen", "others", "between r1 and r2"
    bool locative = false;
    std::vector<int> codes;  // indices into regions
  };
  std::vector<RegionName> region_names;
  bool one_per_region = false;
  // For tasks in the grammar with implicit memory: each memory proposition's variable and what it
  // remembers in words ("the robot has visited lab at least once"), to say why a memory blocks.
  struct Memory {
    int var = -1;
    std::string remembers;
    int sentence = -1;  // the sentence that made it (-1: none known)
  };
  std::vector<Memory> memories;
  // What the compiler said on the way (english/option_warnings.hpp), for the face to print.
  std::vector<Diagnostic> warnings;
  // Where each proposition is declared (for LTLMoP tasks its line under Sensors:, Actions:,
  // Customs:; for a .slugsin file read by load_problem its line under [INPUT] or [OUTPUT]) and where
  // the map is named (RegionFile:), so that findings about them can be located.
  struct Declaration {
    int var = -1;
    std::string kind;  // "sensor", "action", "custom"; "input", "output"
    SourceLocation where;
  };
  std::vector<Declaration> declarations;
  SourceLocation region_file_where;
  std::string file;  // the path it was loaded from (load_problem), for findings about the whole file

  int num_sentences() const { return static_cast<int>(sentences.size()); }
  // The region a valuation is in, "" when the task has no regions or the code names none.
  std::string region_of(const std::vector<bool>& valuation) const;
  // Sets the region variables of `valuation` to region `code` (an index into regions).
  void set_region(std::vector<bool>& valuation, std::size_t code) const;
};

// Each formula line of a .slugsin specification becomes one sentence (its origin is overwritten).
Problem problem_from_slugsin(Gr1Spec spec, InitSemantics semantics = InitSemantics::Standard);

// A compiled LTLMoP task (robotics semantics): its sentences, in file order, are the Problem's.
Problem problem_from_task(english::CompiledTask task);

// Reads a .slugsin file (standard semantics) or an LTLMoP .spec task (robotics semantics, compiled
// with the English compiler). Throws InputError for an unreadable file or an unknown format.
Problem load_problem(const std::string& path);

// The specification with only the background and the requirements of the kept sentences
// (keep[s] for sentence s). Variables stay the same, so BDDs and valuations stay comparable.
Gr1Spec restrict_to(const Problem& problem, const std::vector<bool>& keep);

}  // namespace mnemo::analysis
