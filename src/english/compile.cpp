#include "english/compile.hpp"

#include <filesystem>
#include <sstream>
#include <unordered_map>

#include "english/fast_slow.hpp"
#include "formula/substitution.hpp"
#include "english/lexer.hpp"
#include "english/ltl_spec.hpp"
#include "english/option_warnings.hpp"
#include "english/meaning.hpp"
#include "english/parser.hpp"
#include "english/regions.hpp"
#include "ltlmop/move_lengths.hpp"
#include "ltlmop/region_encoding.hpp"

namespace mnemo::english {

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
  // Fast-slow (english/fast_slow.hpp): the executor takes each transition in the tick it is chosen,
  // so no memory is lost during a motion and the stay-there conditions, the cure for that loss, are
  // left out; with them the environment could cancel every move by pulsing the sensors that set a
  // memory (each stay turns the robot back to where it is), and tasks such as the restaurant would
  // become unrealizable. A sentence's own "stay there" keeps its fast-slow meaning.
  const bool fast_slow = fast_slow_option(file);
  const bool stay_there = options.stay_there && !fast_slow;
  Translation t;
  if (task.grammar == Grammar::Ltl) t.vocabulary = std::move(v);  // read below, once the bits are known
  else t = translate(sentences, std::move(v), MeaningOptions{task.grammar, stay_there});
  task.task_names = t.vocabulary.names();

  // Layer 3: the GR(1) variables (sensors, actions, customs, memories, bits) and the encoding.
  const auto& props = t.vocabulary.propositions();
  std::vector<int> to_spec(props.size(), -1);
  auto declare = [&](PropKind kind, Owner owner) {
    for (std::size_t i = 0; i < props.size(); ++i)
      if (props[i].kind == kind) to_spec[i] = task.spec.add_variable(props[i].name, owner);
  };
  declare(PropKind::Sensor, Owner::Env);
  const bool on_bits = options.region_bits ? *options.region_bits : region_bit_encoding_option(file);
  const ltlmop::RegionCoding coding = on_bits ? ltlmop::RegionCoding::Bits : ltlmop::RegionCoding::OnePerRegion;
  // Fast-slow: the completions are inputs, declared before any output (english/fast_slow.hpp).
  std::vector<int> region_done;
  std::vector<std::pair<std::size_t, int>> action_done;  // (proposition, its completion)
  if (fast_slow) {
    auto where = file.compile_option_where.find("fastslow");
    const SourceLocation option_where =
        where != file.compile_option_where.end() ? where->second : SourceLocation::whole_file(file.path);
    auto declare_completion = [&](const std::string& name, const std::string& of) {
      if (task.spec.find(name) || t.vocabulary.find(name) >= 0)
        throw InputError(option_where, "'fastslow: True' needs the proposition '" + name + "' for the completion of '" + of +
                                           "', and the task has one",
                         {"rename the task's '" + name + "'"});
      return task.spec.add_variable(name, Owner::Env);
    };
    std::vector<std::string> taken;
    for (std::size_t i = 0; i < props.size(); ++i) {
      if (props[i].kind == PropKind::Action) action_done.emplace_back(i, declare_completion(action_completion_name(props[i].name), props[i].name));
      if (props[i].kind == PropKind::Action || props[i].kind == PropKind::Custom || props[i].kind == PropKind::Memory)
        taken.push_back(props[i].name);
    }
    for (const auto& name : region_variable_names(d.pieces, coding, taken))
      region_done.push_back(declare_completion(region_completion_name(name), name));
    task.fast_slow.where = option_where;
  }
  declare(PropKind::Action, Owner::Sys);
  declare(PropKind::Custom, Owner::Sys);
  declare(PropKind::Memory, Owner::Sys);
  // The bits (or one proposition each) encode pieces; a name is the disjunction of its pieces
  // (english/regions.hpp).
  ltlmop::RegionEncoding encoding(d.pieces, task.spec, coding);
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
  std::optional<FastSlowEncoding> slow;
  if (fast_slow) {
    FastSlowVariables vars{region_done, {}};
    for (auto [prop, done] : action_done) vars.action_done.emplace_back(to_spec[prop], done);
    slow.emplace(encoding, std::move(vars), task.fast_slow.where);
    for (int done : region_done) task.fast_slow.region_done.push_back(task.spec.variables[static_cast<std::size_t>(done)].name);
    for (auto [prop, done] : action_done)
      task.fast_slow.action_done.emplace_back(props[prop].name, task.spec.variables[static_cast<std::size_t>(done)].name);
  }
  // How a region and an action read (english/fast_slow.hpp): without fast-slow, as the robot's
  // outputs; with it, elsewhere than in a goal a region is where the robot is (Completion), and a
  // goal must hold of the commands and of what is done alike (Output and Done).
  enum class Reading { Output, Completion, Done };
  auto encoder = [&](Reading reading) {
    return AtomSubstitution([&, reading](int var, bool primed) -> Formula {
      if (static_cast<std::size_t>(var) >= props.size())  // a region bit named in parser: ltl
        return f_atom(direct_var[static_cast<std::size_t>(var) - props.size()], primed);
      const TaskProposition& p = props[static_cast<std::size_t>(var)];
      if (p.kind == PropKind::Stay) return slow ? slow->stay() : encoding.stay();
      const int out = to_spec[static_cast<std::size_t>(var)];
      if (p.kind == PropKind::Region) {
        auto i = static_cast<std::size_t>(name_of[static_cast<std::size_t>(var)]);
        Formula heading = primed ? meaning.next[i] : meaning.now[i];
        return reading == Reading::Output ? heading : slow->done(heading);
      }
      if (p.kind == PropKind::Action && reading == Reading::Done) return f_atom(slow->completion_of(out), primed);
      return f_atom(out, primed);
    });
  };
  AtomSubstitution encode = encoder(Reading::Output), encode_done = encoder(Reading::Completion),
                   encode_all_done = encoder(Reading::Done);
  // "Infinitely often not light" is then the light off and done off, not merely switched off.
  auto encode_goal = [&](const Formula& f) { return f_and(encode(f), encode_all_done(f)); };
  // Pushes one requirement of a sentence, read as the part demands.
  auto push = [&](Part part, const Formula& f, const SourceLocation& where, int origin) {
    if (!fast_slow || part == Part::SysInit) task.spec[part].push_back({encode(f), where, origin});
    else task.spec[part].push_back({part == Part::SysLiveness ? encode_goal(f) : encode_done(f), where, origin});
    if (!fast_slow || part != Part::SysInit) return;
    // The start region holds of where the robot is too (LTLMoP copies it into env_init).
    bool regions_only = true;
    for_each_atom(f, [&](int var, bool) {
      regions_only = regions_only && static_cast<std::size_t>(var) < props.size() &&
                     props[static_cast<std::size_t>(var)].kind == PropKind::Region;
    });
    if (regions_only) task.spec[Part::EnvInit].push_back({encode_done(f), where, origin});
  };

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
        push(c.part, c.formula, out.where, out.index);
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
      push(r.part, r.formula, out.where, s.index);
    }
    task.sentences.push_back(std::move(out));
  }
  for (const auto& m : t.memories)
    task.memories.push_back({m.name, m.remembers, to_spec[static_cast<std::size_t>(m.var)], m.sentence,
                             m.stay && stay_there});
  if (slow) slow->add_requirements(task.spec);
  else encoding.add_topology(task.spec);
  // The eager strategy's forced moves take the shortest route in the map (fast-slow moves are
  // commands whose completion is sensed: ranked by steps).
  if (!slow) task.spec.move_costs = ltlmop::region_move_costs(d.pieces, encoding);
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
