// The cases of LTLMoP's unsynth_simple.spec, cut into one task per case when the test runs.
//
// The file holds one case uncommented and the others as commented blocks, each headed `##Name`
// and followed by its sentences (a leading `#` removed) up to a blank line or the next heading.
// Each case becomes a .spec file in a temporary folder: the settings of the original (its region
// file resolved against the original's folder, the sensors and actions the case names enabled) and
// the case's sentences as the Spec.
#pragma once

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace mnemo::testing {

struct UnsynthCase {
  std::string name;                    // the heading, e.g. "System safety unsatisfiable -- single step"
  std::vector<std::string> sentences;  // as the case writes them
  std::string path;                    // the .spec written for it
};

inline std::vector<UnsynthCase> cut_unsynth_cases(const std::string& original, const std::filesystem::path& folder) {
  std::ifstream in(original);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  std::size_t spec_at = 0;
  while (spec_at < lines.size() && lines[spec_at].rfind("Spec:", 0) != 0) ++spec_at;
  std::vector<UnsynthCase> cases;
  for (std::size_t k = spec_at + 1; k < lines.size(); ++k) {
    const std::string& h = lines[k];
    if (h.rfind("##", 0) != 0 || h.rfind("###", 0) == 0) continue;
    UnsynthCase c;
    c.name = h.substr(2);
    for (std::size_t m = k + 1; m < lines.size(); ++m) {
      std::string s = lines[m];
      if (s.empty() || s.rfind("##", 0) == 0) break;
      if (s[0] == '#') s = s.substr(1);
      c.sentences.push_back(s);
    }
    if (!c.sentences.empty()) cases.push_back(std::move(c));
  }
  const std::filesystem::path base = std::filesystem::path(original).parent_path();
  for (std::size_t n = 0; n < cases.size(); ++n) {
    UnsynthCase& c = cases[n];
    std::string words;
    for (const auto& s : c.sentences) words += " " + s + " ";
    std::ostringstream out;
    bool region_next = false;
    for (std::size_t k = 0; k < spec_at; ++k) {
      std::string line = lines[k];
      if (region_next && !line.empty()) {
        line = (base / line).lexically_normal().string();
        region_next = false;
      }
      if (line.rfind("RegionFile:", 0) == 0) region_next = true;
      // "name, 0": enable the propositions the case speaks of.
      std::smatch m;
      static const std::regex declared(R"(^(\w+), 0$)");
      if (std::regex_match(line, m, declared) &&
          std::regex_search(words, std::regex("\\b" + m[1].str() + "\\b")))
        line = m[1].str() + ", 1";
      out << line << "\n";
    }
    out << "Spec: # Specification in structured English\n";
    for (const auto& s : c.sentences) out << s << "\n";
    c.path = (folder / ("case" + std::to_string(n) + ".spec")).string();
    std::ofstream(c.path) << out.str();
  }
  return cases;
}

}  // namespace mnemo::testing
