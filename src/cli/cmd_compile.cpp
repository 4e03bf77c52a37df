// `mnemo compile SPEC.spec`: structured English (LTLMoP's .spec) to a GR(1) specification.
//
// Writes slugs' input (--slugsin) and/or LTLMoP's JTLV pair (--ltl with --smv); --explain prints
// every sentence with the formulas it became and every memory proposition with what it remembers;
// --decomposed DIR writes LTLMoP's files of the decomposed map (english/decomposed_files.hpp).
// Every output is rendered before the first is written and written atomically, so bad input (exit 2,
// located at file:line:column) leaves no output file behind.
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/load_spec.hpp"
#include "cli/outputs.hpp"
#include "diag/diagnostic.hpp"
#include "english/compile.hpp"
#include "english/decomposed_files.hpp"
#include "english/explain.hpp"
#include "io/slugsin.hpp"
#include "io/text_file.hpp"
#include "ltlmop/jtlv.hpp"

namespace mnemo::cli {

namespace {

struct CompileArgs {
  std::string spec;
  std::string slugsin, ltl, smv;
  std::string grammar;
  std::string decomposed;  // folder
  bool explain = false;
  bool no_stay_there = false;
};

int run_compile(const CompileArgs& args) {
  if (args.ltl.empty() != args.smv.empty())
    throw InputError(SourceLocation{}, "--ltl and --smv go together",
                     {"LTLMoP's JTLV input is a pair of files: give both, e.g. --ltl task.ltl --smv task.smv"});
  english::CompileOptions options;
  if (args.grammar == "structured") options.grammar = english::Grammar::Structured;
  if (args.grammar == "memory") options.grammar = english::Grammar::Memory;
  if (args.grammar == "ltl") options.grammar = english::Grammar::Ltl;
  options.stay_there = !args.no_stay_there;
  // LTLMoP's names: the task's stem with _decomposed.regions, and the .spec itself.
  std::string decomposed_regions, decomposed_spec;
  if (!args.decomposed.empty()) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::is_directory(args.decomposed, ec))
      throw InputError(SourceLocation{}, "--decomposed names no folder: '" + args.decomposed + "'",
                       {"give an existing folder; it receives <task>_decomposed.regions and <task>.spec"});
    std::string stem = fs::path(args.spec).stem().string();
    decomposed_regions = (fs::path(args.decomposed) / (stem + "_decomposed.regions")).string();
    decomposed_spec = (fs::path(args.decomposed) / (stem + ".spec")).string();
    check_writable(decomposed_regions);
    check_writable(decomposed_spec);
  }
  english::CompiledTask task = english::compile_task(args.spec, options);
  report_warnings(task.warnings);

  std::vector<Output> outputs;
  if (!args.slugsin.empty()) outputs.push_back({args.slugsin, write_slugsin(task.spec)});
  if (!args.ltl.empty()) {
    ltlmop::JtlvInput jtlv = ltlmop::write_jtlv(task.spec);
    outputs.push_back({args.smv, jtlv.smv});
    outputs.push_back({args.ltl, jtlv.ltl});
  }
  if (!args.decomposed.empty()) {
    english::DecomposedFiles files = english::decomposed_files(task, read_text_file(args.spec));
    outputs.push_back({decomposed_regions, files.regions});
    outputs.push_back({decomposed_spec, files.spec});
  }
  write_all(outputs);
  for (const Output& out : outputs)
    if (out.path == "-") std::cout << out.content;
  if (args.explain) std::cout << english::explain(task);
  std::ostream& report = (args.slugsin == "-" || args.explain) ? std::cerr : std::cout;
  report << "compiled " << task.sentences.size() << " sentences: " << task.spec.inputs().size() << " inputs, "
         << task.spec.outputs().size() << " outputs, " << task.memories.size() << " memory propositions\n";
  return static_cast<int>(ExitCode::Ok);
}

}  // namespace

Command add_compile_command(CLI::App& parent) {
  auto args = std::make_shared<CompileArgs>();
  CLI::App* app = parent.add_subcommand(
      "compile",
      "Compile a structured-English task (LTLMoP's .spec with its .regions) to GR(1). 'parser: memory' "
      "in CompileOptions selects the grammar with implicit memory, 'parser: ltl' LTLMoP's LTL, else LTLMoP's English. Bad input: exit 2, no output written.");
  app->add_option("SPEC", args->spec, "the task (.spec)")->required();
  app->add_option("--slugsin", args->slugsin, "write slugs' input format ('-': standard output)");
  app->add_option("--ltl", args->ltl, "write the .ltl of LTLMoP's JTLV pair (with --smv)");
  app->add_option("--smv", args->smv, "write the .smv of LTLMoP's JTLV pair (with --ltl)");
  app->add_option("--decomposed", args->decomposed,
                  "write LTLMoP's files of the decomposed map into this folder: <task>_decomposed.regions "
                  "(the pieces p1 .. pN) and <task>.spec with its RegionMapping section rewritten (region -> pieces)");
  app->add_flag("--explain", args->explain,
                "print each sentence, the formulas it became and their part, and each memory proposition");
  app->add_option("--grammar", args->grammar, "override the file's parser: option")
      ->check(CLI::IsMember({"structured", "memory", "ltl"}));
  app->add_flag("--no-stay-there", args->no_stay_there,
                "leave out the stay-there conditions of sensor-triggered memories (to show the forgetting)");
  return {app, [args] { return run_compile(*args); }};
}

}  // namespace mnemo::cli
