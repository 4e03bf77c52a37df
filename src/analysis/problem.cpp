#include "analysis/problem.hpp"

#include <cctype>
#include <filesystem>

#include "english/compile.hpp"
#include "io/slugsin.hpp"
#include "io/text_file.hpp"

namespace mnemo::analysis {

Problem problem_from_task(english::CompiledTask task) {
  Problem p;
  p.semantics = InitSemantics::Robotics;  // LTLMoP's
  // Sentences are numbered by their index in the file; requirements point at that index.
  int largest = -1;
  for (const auto& s : task.sentences) largest = std::max(largest, s.index);
  std::vector<int> renumber(static_cast<std::size_t>(largest + 1), -1);
  for (const auto& s : task.sentences) {
    renumber[static_cast<std::size_t>(s.index)] = p.num_sentences();
    p.sentences.push_back({s.where, s.text});
  }
  p.spec = std::move(task.spec);
  for (auto& part : p.spec.parts)
    for (auto& r : part)
      if (r.origin >= 0 && r.origin <= largest) r.origin = renumber[static_cast<std::size_t>(r.origin)];
      else r.origin = -1;
  p.regions = task.regions;
  p.warnings = std::move(task.warnings);
  for (const auto& m : task.memories) {
    std::string words = m.remembers;
    if (words.rfind("that ", 0) == 0) words = words.substr(5);
    p.memories.push_back({m.var, words});
  }
  for (int b = 0;; ++b) {
    auto v = p.spec.find("bit" + std::to_string(b));
    if (!v) break;
    p.region_bits.push_back(*v);
  }
  return p;
}

std::string Problem::region_of(const std::vector<bool>& valuation) const {
  if (regions.empty() || region_bits.empty()) return "";
  std::size_t code = 0;
  for (int b : region_bits) code = code * 2 + (valuation[static_cast<std::size_t>(b)] ? 1 : 0);
  return code < regions.size() ? regions[code] : "";
}

Problem problem_from_slugsin(Gr1Spec spec, InitSemantics semantics) {
  Problem p;
  p.semantics = semantics;
  for (Part part : kAllParts)
    for (auto& r : spec[part]) {
      r.origin = p.num_sentences();
      std::string text = trim(r.where.text);
      p.sentences.push_back({r.where, text.empty() ? std::string(section_name(part)) : text});
    }
  p.spec = std::move(spec);
  return p;
}

Problem load_problem(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  if (extension == ".slugsin") return problem_from_slugsin(read_slugsin(path));
  if (extension == ".spec") return problem_from_task(english::compile_task(path));
  throw InputError(SourceLocation::whole_file(path),
                   extension.empty() ? "cannot tell the format of a file without an extension"
                                     : "unknown specification format '" + extension + "'",
                   {"expected a .slugsin file (slugs' input format) or a .spec task (LTLMoP's)"});
}

Gr1Spec restrict_to(const Problem& problem, const std::vector<bool>& keep) {
  Gr1Spec out;
  out.variables = problem.spec.variables;
  for (std::size_t k = 0; k < kAllParts.size(); ++k)
    for (const auto& r : problem.spec.parts[k])
      if (r.origin < 0 || keep[static_cast<std::size_t>(r.origin)]) out.parts[k].push_back(r);
  return out;
}

}  // namespace mnemo::analysis
