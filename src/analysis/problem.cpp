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
  for (const auto& n : task.decomposition.names) p.region_names.push_back({n.text, n.locative, n.pieces});
  p.warnings = std::move(task.warnings);
  for (const auto& m : task.memories) {
    std::string words = m.remembers;
    if (words.rfind("that ", 0) == 0) words = words.substr(5);
    const bool known = m.sentence >= 0 && m.sentence <= largest;
    p.memories.push_back({m.var, words, known ? renumber[static_cast<std::size_t>(m.sentence)] : -1});
  }
  auto declared = [&](const std::vector<ltlmop::DeclaredProposition>& props, const char* kind) {
    for (const auto& d : props)
      if (auto var = p.spec.find(d.name); d.enabled && var) p.declarations.push_back({*var, kind, d.where});
  };
  declared(task.file.sensors, "sensor");
  declared(task.file.actions, "action");
  declared(task.file.customs, "custom");
  p.region_file_where = task.file.region_file_where;
  p.file = task.file.path;
  p.one_per_region = !task.region_props.empty();
  for (const auto& name : task.region_props)
    if (auto v = p.spec.find(name)) p.region_bits.push_back(*v);
  for (int b = 0; !p.one_per_region; ++b) {
    auto v = p.spec.find("bit" + std::to_string(b));
    if (!v) break;
    p.region_bits.push_back(*v);
  }
  return p;
}

std::string Problem::region_of(const std::vector<bool>& valuation) const {
  if (regions.empty() || region_bits.empty()) return "";
  if (one_per_region) {
    std::string found;
    for (std::size_t k = 0; k < region_bits.size() && k < regions.size(); ++k) {
      if (!valuation[static_cast<std::size_t>(region_bits[k])]) continue;
      if (!found.empty()) return "";  // two at once: no place
      found = regions[k];
    }
    return found;
  }
  std::size_t code = 0;
  for (int b : region_bits) code = code * 2 + (valuation[static_cast<std::size_t>(b)] ? 1 : 0);
  return code < regions.size() ? regions[code] : "";
}

void Problem::set_region(std::vector<bool>& valuation, std::size_t code) const {
  for (std::size_t k = 0; k < region_bits.size(); ++k)
    valuation[static_cast<std::size_t>(region_bits[k])] =
        one_per_region ? k == code : ((code >> (region_bits.size() - 1 - k)) & 1) != 0;  // bit0 most significant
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

namespace {

// Where each [INPUT] and [OUTPUT] proposition of a .slugsin file is declared: its line.
std::vector<Problem::Declaration> slugsin_declarations(const std::string& path, const Gr1Spec& spec) {
  std::vector<Problem::Declaration> out;
  const std::string text = read_text_file(path);
  const char* kind = nullptr;
  int line_number = 0;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(begin, end - begin);
    begin = end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string name = trim(line);
    if (name.empty() || name[0] == '#') continue;
    if (name[0] == '[') {
      kind = name == "[INPUT]" ? "input" : name == "[OUTPUT]" ? "output" : nullptr;
      continue;
    }
    if (!kind) continue;
    if (auto var = spec.find(name))
      out.push_back({*var, kind, {path, line_number, static_cast<int>(line.find(name)) + 1,
                                  static_cast<int>(name.size()), line}});
  }
  return out;
}

}  // namespace

Problem load_problem(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  if (extension == ".slugsin") {
    Problem p = problem_from_slugsin(read_slugsin(path));
    p.file = path;
    p.declarations = slugsin_declarations(path, p.spec);
    return p;
  }
  if (extension == ".spec") {
    Problem p = problem_from_task(english::compile_task(path));
    p.file = path;
    return p;
  }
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
