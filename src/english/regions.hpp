// The task's regions on the decomposed map (layer 3): what a region name means on the region bits.
//
// LTLMoP's `decompose` step (decompose/decomposition.hpp) cuts the map into pieces, each covered by
// exactly one combination of the named regions and the locatives the sentences use; the region bits
// encode pieces (ltlmop/region_encoding.hpp over Decomposition::pieces, piece k having code k).
// Each name the task may say (a region of the map, a locative under Locative::name(), `others`)
// is then the disjunction of its pieces' codes, as LTLMoP rewrites `r1` into `p12` or `others` into
// `p1 | p2 | ...`. When no region overlaps another and there are no locatives, every region is one
// piece with its old code, so the specification is the one the map gave before decomposition.
#pragma once

#include <vector>

#include "decompose/decomposition.hpp"
#include "english/ast.hpp"
#include "formula/formula.hpp"
#include "ltlmop/region_encoding.hpp"
#include "ltlmop/spec_file.hpp"

namespace mnemo::english {

// Every locative the sentences use, once each (operator==), in the order of first use.
std::vector<decompose::Locative> collect_locatives(const std::vector<Sentence>& sentences);

// The file's `decompose:` option; LTLMoP decomposes unless told `decompose: False`.
bool decompose_option(const ltlmop::SpecFile& file);

// Per name of the decomposition (its index in Decomposition::names): the disjunction of the codes
// of its pieces, read now and in the next state.
struct NameMeanings {
  std::vector<Formula> now, next;
};
NameMeanings name_meanings(const decompose::Decomposition& d, const ltlmop::RegionEncoding& encoding);

}  // namespace mnemo::english
