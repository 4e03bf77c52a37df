#include "english/option_warnings.hpp"

#include <algorithm>

namespace mnemo::english {

namespace {

Diagnostic at_option(const ltlmop::SpecFile& file, const std::string& key, Severity severity, std::string message,
                     std::vector<std::string> notes) {
  auto it = file.compile_option_where.find(key);
  SourceLocation where = it != file.compile_option_where.end() ? it->second : SourceLocation::whole_file(file.path);
  return {severity, where, std::move(message), std::move(notes)};
}

}  // namespace

const std::vector<std::string>& known_compile_options() {
  static const std::vector<std::string> known = {"parser",    "decompose", "use_region_bit_encoding", "convexify",
                                                 "fastslow",  "synthesizer", "symbolic"};
  return known;
}

std::optional<bool> option_flag(const std::string& value) {
  if (value == "True" || value == "true" || value == "1") return true;
  if (value == "False" || value == "false" || value == "0") return false;
  return std::nullopt;
}

bool region_bit_encoding_option(const ltlmop::SpecFile& file) {
  auto it = file.compile_options.find("use_region_bit_encoding");
  if (it == file.compile_options.end()) return true;
  return option_flag(it->second).value_or(true);
}

bool convexify_option(const ltlmop::SpecFile& file) {
  auto it = file.compile_options.find("convexify");
  if (it == file.compile_options.end()) return false;
  return option_flag(it->second).value_or(false);
}

bool fast_slow_option(const ltlmop::SpecFile& file) {
  auto it = file.compile_options.find("fastslow");
  if (it == file.compile_options.end()) return false;
  return option_flag(it->second).value_or(false);
}

std::vector<Diagnostic> option_warnings(const ltlmop::SpecFile& file) {
  std::vector<Diagnostic> out;
  for (const auto& [key, value] : file.compile_options) {
    const auto& known = known_compile_options();
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      std::vector<std::string> notes;
      if (auto close = closest_name(key, known); !close.empty()) notes.push_back("did you mean '" + close + "'?");
      notes.push_back("LTLMoP's options: parser, decompose, use_region_bit_encoding, convexify, fastslow, synthesizer, symbolic");
      out.push_back(at_option(file, key, Severity::Warning, "unknown compile option '" + key + "' is ignored", notes));
      continue;
    }
    if (key == "parser") continue;  // an unknown grammar is an error (english/compile.cpp)
    if (key == "synthesizer") {
      out.push_back(at_option(file, key, Severity::Note, "'synthesizer: " + value + "' is accepted and not used",
                              {"mnemo synthesizes with its own GR(1) solver (BuDDy) whatever the option says"}));
      continue;
    }
    std::optional<bool> flag = option_flag(value);
    if (!flag) {
      out.push_back(at_option(file, key, Severity::Warning, "'" + key + ": " + value + "' is not True or False; the default is kept",
                              {"write '" + key + ": True' or '" + key + ": False'"}));
      continue;
    }
    if (key == "symbolic") {
      out.push_back(at_option(file, key, Severity::Note, "'symbolic: " + value + "' is accepted and not used",
                              {"choose a symbolic controller on the command line: 'mnemo synth --symbolic', 'simulate --symbolic'"}));
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const Diagnostic& a, const Diagnostic& b) { return a.where.line < b.where.line; });
  return out;
}

}  // namespace mnemo::english
