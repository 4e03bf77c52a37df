#include "analysis/repair_sentences.hpp"

#include <algorithm>
#include <filesystem>
#include <map>

#include "english/compile.hpp"
#include "io/slugsin.hpp"
#include "io/text_file.hpp"
#include "ltlmop/region_map.hpp"
#include "ltlmop/spec_file.hpp"

namespace mnemo::analysis {

namespace {

std::string var_name(const Problem& p, int var) { return p.spec.variables[static_cast<std::size_t>(var)].name; }
bool is_sensor(const Problem& p, int var) { return p.spec.variables[static_cast<std::size_t>(var)].owner == Owner::Env; }

std::string english_clause(const Problem& p, const Clause& c) {
  if (c.kind == Clause::Kind::Region)
    return std::string(c.positive ? "you were in " : "you were not in ") + p.region_names[static_cast<std::size_t>(c.index)].name;
  const std::string name = var_name(p, c.index);
  if (is_sensor(p, c.index)) return std::string(c.positive ? "you were sensing " : "you did not sense ") + name;
  return std::string(c.positive ? "you were activating " : "you did not activate ") + name;
}

std::string ltl_name(const Problem& p, int var) { return std::string(is_sensor(p, var) ? "e." : "s.") + var_name(p, var); }

std::string ltl_clause(const Problem& p, const Clause& c) {
  const std::string name = c.kind == Clause::Kind::Region ? std::string("s.") + p.region_names[static_cast<std::size_t>(c.index)].name
                                                          : ltl_name(p, c.index);
  return std::string(c.positive ? "" : "!") + name;
}

std::string join(const std::vector<std::string>& parts, const std::string& by) {
  std::string out;
  for (const auto& s : parts) out += std::string(out.empty() ? "" : by) + s;
  return out;
}

std::vector<std::string> split(const std::string& text, bool& final_newline) {
  std::vector<std::string> lines;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    lines.push_back(text.substr(begin, end - begin));
    begin = end + 1;
  }
  final_newline = !text.empty() && text.back() == '\n';
  return lines;
}

// The last line of an English sentence that is only an assumption, else of any sentence.
int english_place(const Problem& p) {
  std::vector<int> env(p.sentences.size(), 0), sys(p.sentences.size(), 0);
  for (Part part : kAllParts)
    for (const auto& r : p.spec[part]) {
      if (r.origin < 0) continue;
      const bool environment = part == Part::EnvInit || part == Part::EnvTrans || part == Part::EnvLiveness;
      (environment ? env : sys)[static_cast<std::size_t>(r.origin)] = 1;
    }
  int last_assumption = 0, last = 0;
  for (std::size_t s = 0; s < p.sentences.size(); ++s) {
    const int line = p.sentences[s].where.line;
    last = std::max(last, line);
    if (env[s] && !sys[s]) last_assumption = std::max(last_assumption, line);
  }
  return last_assumption > 0 ? last_assumption : last;
}

}  // namespace

TaskLanguage task_language(const std::string& text, const std::string& path) {
  if (std::filesystem::path(path).extension() == ".slugsin") return TaskLanguage::Slugsin;
  switch (english::grammar_of(ltlmop::parse_spec_file(text, path), {})) {
    case english::Grammar::Memory: return TaskLanguage::Memory;
    case english::Grammar::Ltl: return TaskLanguage::Ltl;
    default: return TaskLanguage::English;
  }
}

const char* language_name(TaskLanguage l) {
  switch (l) {
    case TaskLanguage::English: return "structured English";
    case TaskLanguage::Memory: return "the memory grammar";
    case TaskLanguage::Ltl: return "LTL (parser: ltl)";
    case TaskLanguage::Slugsin: return "slugsin";
  }
  return "";
}

std::string assumption_sentence(const Problem& p, TaskLanguage l, const MinedAssumption& a) {
  const std::string s = var_name(p, a.sensor);
  switch (l) {
    case TaskLanguage::English:
    case TaskLanguage::Memory: {
      if (a.liveness) return std::string("Infinitely often ") + (a.value ? "" : "not ") + s + ".";
      if (a.when.empty()) return std::string("Always ") + (a.value ? "" : "not ") + s + ".";
      std::vector<std::string> clauses;
      for (const Clause& c : a.when) clauses.push_back(english_clause(p, c));
      return std::string("If ") + join(clauses, " and ") + std::string(" then do ") + (a.value ? "" : "not ") + s + ".";
    }
    case TaskLanguage::Ltl: {
      const std::string lit = std::string(a.value ? "" : "!") + ltl_name(p, a.sensor);
      if (a.liveness) return std::string("[]<>(") + lit + ")";
      if (a.when.empty()) return std::string("[](next(") + lit + "))";
      std::vector<std::string> clauses;
      for (const Clause& c : a.when) clauses.push_back(ltl_clause(p, c));
      return std::string("[]((") + join(clauses, " & ") + std::string(") -> next(") + lit + "))";
    }
    case TaskLanguage::Slugsin: {
      if (a.liveness) return a.value ? s : std::string("! ") + s;
      // when -> s' = v, as the disjunction of the negated conditions and the conclusion.
      std::vector<std::string> terms;
      for (const Clause& c : a.when) terms.push_back(c.positive ? std::string("! ") + var_name(p, c.index) : var_name(p, c.index));
      terms.push_back(a.value ? s + "'" : std::string("! ") + s + "'");
      std::string out = terms.back();
      for (std::size_t k = terms.size() - 1; k-- > 0;) out = std::string("| ") + terms[k] + std::string(" ") + out;
      return out;
    }
  }
  return "";
}

TextEdit place_assumptions(const Problem& p, TaskLanguage l, const std::string& text,
                           const std::vector<MinedAssumption>& assumptions) {
  TextEdit edit;
  if (l == TaskLanguage::English || l == TaskLanguage::Memory) {
    Insertion in{english_place(p), {}};
    for (const auto& a : assumptions) in.lines.push_back(assumption_sentence(p, l, a));
    edit.insertions.push_back(std::move(in));
    return edit;
  }
  if (l == TaskLanguage::Ltl) {
    int dashes = 0;
    for (const auto& line : ltlmop::parse_spec_file(text, p.file).spec) {
      const std::string t = trim(line.text);
      if (!t.empty() && t.find_first_not_of('-') == std::string::npos) {
        dashes = line.line;
        break;
      }
    }
    Insertion in{std::max(0, dashes - 1), {}};
    for (const auto& a : assumptions) in.lines.push_back(assumption_sentence(p, l, a));
    edit.insertions.push_back(std::move(in));
    return edit;
  }
  // .slugsin: at the end of the section, where its last formula line is.
  bool final_newline = false;
  const std::vector<std::string> lines = split(text, final_newline);
  std::map<std::string, std::vector<std::string>> by_section;
  for (const auto& a : assumptions)
    by_section[a.liveness ? "[ENV_LIVENESS]" : "[ENV_TRANS]"].push_back(assumption_sentence(p, l, a));
  for (auto& [header, formulas] : by_section) {
    int last = -1;
    bool inside = false;
    for (std::size_t k = 0; k < lines.size(); ++k) {
      const std::string t = trim(lines[k]);
      if (!t.empty() && t[0] == '[') inside = t == header;
      if (inside && !t.empty() && t[0] != '#') last = static_cast<int>(k) + 1;
    }
    if (last < 0) {
      formulas.insert(formulas.begin(), {"", header});
      last = static_cast<int>(lines.size());
      edit.insertions.push_back({last, formulas, 2});
    } else {
      edit.insertions.push_back({last, formulas});
    }
  }
  std::sort(edit.insertions.begin(), edit.insertions.end(),
            [](const Insertion& x, const Insertion& y) { return x.after < y.after; });
  return edit;
}

std::string edited_text(const std::string& text, const TextEdit& edit, std::vector<int>* added) {
  bool final_newline = false;
  const std::vector<std::string> lines = split(text, final_newline);
  std::vector<std::string> out;
  std::size_t next = 0;
  auto insert_after = [&](int line) {
    for (; next < edit.insertions.size() && edit.insertions[next].after == line; ++next) {
      const Insertion& in = edit.insertions[next];
      for (std::size_t k = 0; k < in.lines.size(); ++k) {
        out.push_back(in.lines[k]);
        if (added && k >= in.headers) added->push_back(static_cast<int>(out.size()));
      }
    }
  };
  insert_after(0);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const int number = static_cast<int>(k) + 1;
    out.push_back(number == edit.comment_out ? std::string("# ") + lines[k] : lines[k]);
    insert_after(number);
  }
  std::string result;
  for (std::size_t k = 0; k < out.size(); ++k) result += out[k] + (k + 1 < out.size() ? "\n" : "");
  const bool appended = !edit.insertions.empty() && edit.insertions.back().after == static_cast<int>(lines.size());
  if (final_newline || appended) result += "\n";
  return result;
}

Problem problem_from_text(const std::string& text, const std::string& path, InitSemantics semantics) {
  Problem p;
  if (std::filesystem::path(path).extension() == ".slugsin") {
    p = problem_from_slugsin(parse_slugsin(text, path), semantics);
  } else {
    const ltlmop::SpecFile file = ltlmop::parse_spec_file(text, path);
    p = problem_from_task(english::compile_spec(file, ltlmop::read_region_map(file.region_path())));
  }
  p.semantics = semantics;
  p.file = path;
  return p;
}

}  // namespace mnemo::analysis
