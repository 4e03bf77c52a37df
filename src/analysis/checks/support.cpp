#include "analysis/checks/support.hpp"

#include <algorithm>
#include <set>

#include "synth/bdd_manager.hpp"

namespace mnemo::analysis {

bdd current_cube(const SymbolicGame& game) { return game.inputs & game.outputs; }

bdd holds(int var) { return bdd_ithvar(BddManager::unprimed(var)); }

bdd region_states(const Problem& problem, std::size_t code) {
  if (problem.region_bits.empty()) return bddfalse;
  bdd states = bddtrue;
  if (problem.one_per_region) {  // use_region_bit_encoding: False: region k's own proposition
    if (code >= problem.region_bits.size()) return bddfalse;
    for (std::size_t k = 0; k < problem.region_bits.size(); ++k)
      states &= k == code ? holds(problem.region_bits[k]) : !holds(problem.region_bits[k]);
    return states;
  }
  const std::size_t n = problem.region_bits.size();
  for (std::size_t i = 0; i < n; ++i) {  // bit0 is the most significant
    const bool set = ((code >> (n - 1 - i)) & 1) != 0;
    const bdd b = holds(problem.region_bits[i]);
    states &= set ? b : !b;
  }
  return states;
}

std::vector<bool> example_valuation(const Problem& problem, const bdd& states) {
  const bdd one = bdd_fullsatone(states);
  std::vector<bool> v(static_cast<std::size_t>(problem.spec.num_vars()));
  for (int k = 0; k < problem.spec.num_vars(); ++k) v[static_cast<std::size_t>(k)] = (one & holds(k)) != bddfalse;
  return v;
}

std::string describe_valuation(const Problem& problem, const std::vector<bool>& valuation) {
  const auto& vars = problem.spec.variables;
  std::string out;
  if (problem.regions.empty()) {
    for (std::size_t k = 0; k < vars.size(); ++k)
      out += (out.empty() ? "" : ", ") + vars[k].name + " = " + (valuation[k] ? "1" : "0");
    return out;
  }
  const std::string region = problem.region_of(valuation);
  out = region.empty() ? "outside every region" : "in " + region;
  std::string sensed;
  for (std::size_t k = 0; k < vars.size(); ++k)
    if (vars[k].owner == Owner::Env && valuation[k]) sensed += (sensed.empty() ? "" : " and ") + vars[k].name;
  return out + ", sensing " + (sensed.empty() ? "nothing" : sensed);
}

SourceLocation whole_file(const Problem& problem) {
  std::string file = problem.file;
  if (file.empty() && !problem.sentences.empty()) file = problem.sentences.front().where.file;
  return SourceLocation::whole_file(file);
}

SourceLocation sentence_where(const Problem& problem, int s) {
  if (s < 0 || s >= problem.num_sentences()) return whole_file(problem);
  return problem.sentences[static_cast<std::size_t>(s)].where;
}

std::vector<int> sentences_in(const Problem& problem, Part part) {
  std::set<int> found;
  for (const Requirement& r : problem.spec[part])
    if (r.origin >= 0) found.insert(r.origin);
  return {found.begin(), found.end()};
}

Finding warning(const char* check, SourceLocation where, std::string message, std::vector<std::string> notes,
                std::vector<int> sentences) {
  Finding f;
  f.check = check;
  f.diagnostic = Diagnostic{Severity::Warning, std::move(where), std::move(message), std::move(notes)};
  f.sentences = std::move(sentences);
  return f;
}

}  // namespace mnemo::analysis
