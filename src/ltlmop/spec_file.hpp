// LTLMoP's task file (.spec): its settings and the specification text, as written.
//
// Sections `=== SETTINGS ===` and `=== SPECIFICATION ===`; headers `Word:` (a `#` comment may follow
// on the header line) each followed by one value a line up to the next blank line or header.
// Sensors and Actions are `name, 0|1` (1 = enabled; only enabled ones enter the specification);
// Customs are internal system propositions; CompileOptions are `key: value`. The `Spec:` text keeps
// every line (blank and `#` lines included) with its line number in the file, so diagnostics on the
// compiled sentences point at the true place.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "diag/diagnostic.hpp"

namespace mnemo::ltlmop {

struct DeclaredProposition {
  std::string name;
  bool enabled = true;
  SourceLocation where;
};

struct SpecLine {
  int line = 0;        // 1-based line number in the .spec file
  std::string text;    // the line as written (no newline)
};

struct SpecFile {
  std::string path;                              // as given to read_spec_file
  std::vector<DeclaredProposition> sensors;      // in file order
  std::vector<DeclaredProposition> actions;
  std::vector<DeclaredProposition> customs;      // always enabled
  std::string region_file;                       // as written (relative to the .spec's folder)
  SourceLocation region_file_where;
  std::map<std::string, std::string> compile_options;  // "parser" -> "structured", ...
  std::map<std::string, SourceLocation> compile_option_where;  // each option's key, for its warnings
  std::vector<std::pair<std::string, std::string>> region_mapping;  // "living" -> "p4", as written
  std::vector<SpecLine> spec;                    // the Spec: section, every line

  // The region file's path resolved against the .spec's folder.
  std::string region_path() const;
  std::vector<std::string> enabled_sensors() const;
  std::vector<std::string> enabled_actions() const;
};

// Throws InputError (file:line:column) on a malformed file.
SpecFile read_spec_file(const std::string& path);
SpecFile parse_spec_file(const std::string& text, const std::string& path);

}  // namespace mnemo::ltlmop
