#include "english/compile.hpp"

#include <filesystem>
#include <sstream>
#include <unordered_map>

#include "english/lexer.hpp"
#include "english/ltl_spec.hpp"
#include "english/option_warnings.hpp"
#include "english/meaning.hpp"
#include "english/parser.hpp"
#include "english/regions.hpp"
#include "ltlmop/region_encoding.hpp"

namespace mnemo::english {

namespace {

// f with every atom replaced: shared subformulas are rewritten once.
class Substitution {
 public:
  explicit Substitution(std::function<Formula(int, bool)> atom) : atom_(std::move(atom)) {}
  Formula operator()(const Formula& f) {
    auto it = memo_.find(f.get());
    if (it != memo_.end()) return it->second;
    Formula out;
    switch (f->op) {
      case Op::False:
      case Op::True: out = f; break;
      case Op::Atom: out = atom_(f->var, f->primed); break;
      case Op::Not: out = f_not((*this)(f->lhs)); break;
      case Op::And: out = f_and((*this)(f->lhs), (*this)(f->rhs)); break;
      case Op::Or: out = f_or((*this)(f->lhs), (*this)(f->rhs)); break;
      case Op::Xor: out = f_xor((*this)(f->lhs), (*this)(f->rhs)); break;
      case Op::Implies: out = f_implies((*this)(f->lhs), (*this)(f->rhs)); break;
      case Op::Iff: out = f_iff((*this)(f->lhs), (*this)(f->rhs)); break;
    }
    memo_.emplace(f.get(), out);
    return out;
  }

 private:
  std::function<Formula(int, bool)> atom_;
  std::unordered_map<const FormulaNode*, Formula> memo_;
};

}  // namespace

Grammar grammar_of(const ltlmop::SpecFile& file, const CompileOptions& options) {
  if (options.grammar) return *options.grammar;
  auto it = file.compile_options.find("parser");
  if (it == file.compile_options.end() || it->second == "structured") return Grammar::Structured;
  if (it->second == "memory") return Grammar::Memory;
  if (it->second == "ltl") return Grammar::Ltl;
  auto where = file.compile_option_where.find("parser");
  std::vector<std::string> notes;
  if (auto close = closest_name(it->second, {"structured", "memory", "ltl"}); !close.empty())
    notes.push_back("did you mean '" + close + "'?");
  notes.insert(notes.end(), {"CompileOptions: 'parser: structured' (LTLMoP's grammar), 'parser: memory' (implicit memory) "
                    "or 'parser: ltl' (LTLMoP's LTL)",
                    "or choose on the command line with --grammar structured|memory|ltl"});
  throw InputError(where != file.compile_option_where.end() ? where->second : SourceLocation::whole_file(file.path),
                   "unsupported parser '" + it->second + "'", notes);
}

CompiledTask compile_task(const std::string& spec_path, const CompileOptions& options) {
  ltlmop::SpecFile file = ltlmop::read_spec_file(spec_path);
  if (file.region_file.empty())
    throw InputError(SourceLocation::whole_file(spec_path), "the task names no region file",
                     {"add a 'RegionFile:' header followed by the .regions file's relative path"});
  std::string region_path = file.region_path();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(region_path, ec))
    throw InputError(file.region_file_where, "region file '" + file.region_file + "' does not exist",
                     {"looked for " + region_path, "RegionFile: is relative to the .spec file's folder"});
  return compile_spec(file, ltlmop::read_region_map(region_path), options);
}

CompiledTask compile_spec(const ltlmop::SpecFile& file, const ltlmop::RegionMap& map, const CompileOptions& options) {
  CompiledTask task;
  task.grammar = grammar_of(file, options);
  task.file = file;
  task.warnings = option_warnings(file);

  // Layer 1: sentences.
  std::vector<Sentence> sentences;
  if (task.grammar != Grammar::Ltl) sentences = parse_sentences(split_sentences(file.spec, file.path), task.grammar);

  // The map cut into pieces by its regions and the sentences' locatives (LTLMoP decomposes unless
  // the file says `decompose: False`).
  decompose::Options cut;
  cut.decompose = decompose_option(file);
  cut.convexify = convexify_option(file);
  task.decomposition = decompose::decompose(map, collect_locatives(sentences), cut);
  const decompose::Decomposition& d = task.decomposition;

  // Layer 2: meaning, over the task's propositions with each region name a proposition.
  Vocabulary v;
  for (const auto& p : file.sensors) {
    if (p.enabled) v.add(p.name, PropKind::Sensor);
    else v.disabled.push_back(p.name);
  }
  for (const auto& p : file.actions) {
    if (p.enabled) v.add(p.name, PropKind::Action);
    else v.disabled.push_back(p.name);
  }
  for (const auto& p : file.customs) v.add(p.name, PropKind::Custom);
  std::vector<int> region_var;  // per name of the decomposition
  for (const auto& name : d.names) {
    if (v.find(name.name) >= 0)
      throw InputError(name.where, "region '" + name.text + "' has the name of a proposition of the task",
                       {"rename the region or the proposition"});
    region_var.push_back(v.add(name.name, PropKind::Region));
  }
  v.add("stay_there", PropKind::Stay);
  Translation t;
  if (task.grammar == Grammar::Ltl) t.vocabulary = std::move(v);  // read below, once the bits are known
  else t = translate(sentences, std::move(v), MeaningOptions{task.grammar, options.stay_there});
  task.task_names = t.vocabulary.names();

  // Layer 3: the GR(1) variables (sensors, actions, customs, memories, bits) and the encoding.
  const auto& props = t.vocabulary.propositions();
  std::vector<int> to_spec(props.size(), -1);
  auto declare = [&](PropKind kind, Owner owner) {
    for (std::size_t i = 0; i < props.size(); ++i)
      if (props[i].kind == kind) to_spec[i] = task.spec.add_variable(props[i].name, owner);
  };
  declare(PropKind::Sensor, Owner::Env);
  declare(PropKind::Action, Owner::Sys);
  declare(PropKind::Custom, Owner::Sys);
  declare(PropKind::Memory, Owner::Sys);
  // The bits (or one proposition each) encode pieces; a name is the disjunction of its pieces
  // (english/regions.hpp).
  const bool on_bits = options.region_bits ? *options.region_bits : region_bit_encoding_option(file);
  ltlmop::RegionEncoding encoding(d.pieces, task.spec,
                                  on_bits ? ltlmop::RegionCoding::Bits : ltlmop::RegionCoding::OnePerRegion);
  task.regions = encoding.region_names();
  if (!on_bits)
    for (int var : encoding.bit_vars()) task.region_props.push_back(task.spec.variables[static_cast<std::size_t>(var)].name);
  NameMeanings meaning = name_meanings(d, encoding);
  std::vector<int> name_of(props.size(), -1);
  for (std::size_t i = 0; i < region_var.size(); ++i) name_of[static_cast<std::size_t>(region_var[i])] = static_cast<int>(i);
  // The region variables a parser: ltl formula may name directly: the bits, or the pieces'
  // propositions that are not names of the task already (a region named as its one piece is read
  // as the region).
  std::vector<std::string> direct;
  std::vector<int> direct_var;
  for (int b : encoding.bit_vars()) {
    const std::string& name = task.spec.variables[static_cast<std::size_t>(b)].name;
    if (t.vocabulary.find(name) >= 0) continue;
    direct.push_back(name);
    direct_var.push_back(b);
  }
  Substitution encode([&](int var, bool primed) -> Formula {
    if (static_cast<std::size_t>(var) >= props.size())  // a region bit named in parser: ltl
      return f_atom(direct_var[static_cast<std::size_t>(var) - props.size()], primed);
    const TaskProposition& p = props[static_cast<std::size_t>(var)];
    if (p.kind == PropKind::Stay) return encoding.stay();
    if (p.kind == PropKind::Region) {
      auto i = static_cast<std::size_t>(name_of[static_cast<std::size_t>(var)]);
      return primed ? meaning.next[i] : meaning.now[i];
    }
    return f_atom(to_spec[static_cast<std::size_t>(var)], primed);
  });

  if (task.grammar == Grammar::Ltl) {
    task.task_names.insert(task.task_names.end(), direct.begin(), direct.end());
    std::vector<LtlLine> lines = read_ltl_spec(file.spec, file.path, t.vocabulary, direct);
    for (std::size_t i = 0; i < lines.size(); ++i) {
      CompiledSentence out;
      out.index = static_cast<int>(i);
      out.where = lines[i].where;
      out.text = lines[i].text;
      for (const auto& c : lines[i].conjuncts) {
        auto& part = task.spec[c.part];
        out.requirements.push_back({c.part, c.formula, part.size()});
        part.push_back({encode(c.formula), out.where, out.index});
      }
      task.sentences.push_back(std::move(out));
    }
  }
  for (std::size_t i = 0; i < sentences.size(); ++i) {
    const Sentence& s = sentences[i];
    CompiledSentence out;
    out.index = s.index;
    out.where = s.source.where();
    out.text = s.source.text;
    out.form = s.form;
    for (const auto& r : t.sentences[i].requirements) {
      auto& part = task.spec[r.part];
      out.requirements.push_back({r.part, r.formula, part.size()});
      part.push_back({encode(r.formula), out.where, s.index});
    }
    task.sentences.push_back(std::move(out));
  }
  for (const auto& m : t.memories)
    task.memories.push_back({m.name, m.remembers, to_spec[static_cast<std::size_t>(m.var)], m.sentence,
                             m.stay && options.stay_there});
  encoding.add_topology(task.spec);
  check_parts(task.spec);
  return task;
}

int count_task_words(const CompiledTask& task) {
  int words = 0;
  for (const auto& s : task.sentences) {
    if (s.form == Form::EnvStarts || s.form == Form::RobotStarts) continue;
    bool environment_only = !s.requirements.empty();
    for (const auto& r : s.requirements)
      environment_only = environment_only && (r.part == Part::EnvInit || r.part == Part::EnvTrans ||
                                              r.part == Part::EnvLiveness);
    if (environment_only) continue;
    std::istringstream in(s.text);
    std::string w;
    while (in >> w) ++words;
  }
  return words;
}

}  // namespace mnemo::english
