#include "english/explain.hpp"

#include <sstream>

namespace mnemo::english {

std::string part_description(Part p) {
  switch (p) {
    case Part::EnvInit: return "environment initial";
    case Part::SysInit: return "system initial";
    case Part::EnvTrans: return "environment safety";
    case Part::SysTrans: return "system safety";
    case Part::EnvLiveness: return "environment liveness";
    case Part::SysLiveness: return "system liveness";
  }
  return "";
}

namespace {

const char* temporal(Part p) {
  switch (p) {
    case Part::EnvInit:
    case Part::SysInit: return "";
    case Part::EnvTrans:
    case Part::SysTrans: return "G ";
    default: return "GF ";
  }
}

}  // namespace

std::vector<std::string> shown_names(const CompiledTask& task) {
  // Locatives in the user's words, bracketed so that the phrase reads as one proposition.
  const decompose::Decomposition& d = task.decomposition;
  std::vector<std::string> shown = task.task_names;
  for (auto& name : shown) {
    int i = d.find(name);
    if (i >= 0 && d.names[static_cast<std::size_t>(i)].locative) name = "[" + d.names[static_cast<std::size_t>(i)].text + "]";
  }
  return shown;
}

std::string form_words(Form form) {
  std::string words = form_name(form);
  const char* type = memory_type(form);
  if (*type) words += std::string(" (Table I type ") + type + ")";
  return words;
}

std::string requirement_words(const CompiledRequirement& r, const std::vector<std::string>& shown) {
  return std::string(temporal(r.part)) + "(" + to_infix(r.formula, shown) + ")";
}

std::string memory_words(const CompiledTask& task, const CompiledMemory& m) {
  std::string words = "remembers " + m.remembers + " (from line " +
                      std::to_string(task.sentences[static_cast<std::size_t>(m.sentence)].where.line) + ")";
  if (m.stay) words += "; stays there when it turns true";
  return words;
}

std::string explain(const CompiledTask& task) {
  const decompose::Decomposition& d = task.decomposition;
  const std::vector<std::string> shown = shown_names(task);
  std::ostringstream out;
  out << task.file.path << ": " << (task.grammar == Grammar::Memory ? "grammar with implicit memory"
                                    : task.grammar == Grammar::Ltl ? "LTLMoP's LTL (parser: ltl)"
                                                                   : "LTLMoP's structured English")
      << ", " << task.sentences.size() << " sentences\n";
  for (const auto& s : task.sentences) {
    out << "\n" << s.where.file << ":" << s.where.line << ":" << s.where.column << ": " << s.text << "\n";
    out << "  form: " << form_words(s.form) << "\n";
    for (const auto& r : s.requirements) out << "  " << part_description(r.part) << ": " << requirement_words(r, shown) << "\n";
  }
  if (!task.memories.empty()) {
    out << "\nmemory propositions:\n";
    for (const auto& m : task.memories) out << "  " << m.name << ": " << memory_words(task, m) << "\n";
  }
  if (task.fast_slow.on()) {
    // The sentences above are read on commands and completions (english/fast_slow.hpp).
    out << "\nfast-slow (" << task.fast_slow.where.file << ":" << task.fast_slow.where.line
        << "): actions and moves take time; the robot senses their completion:\n";
    for (const auto& [action, done] : task.fast_slow.action_done) out << "  " << done << ": " << action << " is done\n";
    out << "  where the robot is:";
    for (const auto& done : task.fast_slow.region_done) out << " " << done;
    out << " (beside the region propositions, which say where it heads)\n"
        << "  a goal holds of the commands and the completions alike; elsewhere a region is where the robot is\n";
  }
  if (d.piece_count() > 0) {
    out << "\nregions on the map's " << d.piece_count() << " pieces (code and label):\n";
    for (const auto& name : d.names) {
      out << "  " << name.text << ":";
      const char* comma = " ";
      for (int k : name.pieces) {
        out << comma << k << " (" << d.pieces.regions[static_cast<std::size_t>(d.piece_region[static_cast<std::size_t>(k)])].name << ")";
        comma = ", ";
      }
      out << "\n";
    }
  }
  return out.str();
}

}  // namespace mnemo::english
