// The cases of LTLMoP's unsynth_simple.spec, cut into one task per case when the test runs.
//
// The file holds one case uncommented and the others as commented blocks, each headed `##Name`
// and followed by its sentences (a leading `#` removed) up to a blank line or the next heading.
// Each case becomes a .spec file in a temporary folder: the settings of the original (its region
// file resolved against the original's folder, the sensors and actions the case names enabled) and
// the case's sentences as the Spec.
#pragma once

#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace mnemo::testing {

inline bool is_word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// "name, 0" -> "name"; anything else -> "".
inline std::string declared_disabled(const std::string& line) {
  const std::string suffix = ", 0";
  if (line.size() <= suffix.size() || line.compare(line.size() - suffix.size(), suffix.size(), suffix) != 0) return "";
  std::string name = line.substr(0, line.size() - suffix.size());
  for (char c : name)
    if (!is_word_char(c)) return "";
  return name;
}

// Whether `text` has `word` as a whole word.
inline bool mentions_word(const std::string& text, const std::string& word) {
  for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) {
    bool starts = at == 0 || !is_word_char(text[at - 1]);
    bool ends = at + word.size() == text.size() || !is_word_char(text[at + word.size()]);
    if (starts && ends) return true;
  }
  return false;
}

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
      // (By hand, not std::regex: GCC 12 warns falsely inside <regex> under ASan, and warnings are errors.)
      std::string name = declared_disabled(line);
      if (!name.empty() && mentions_word(words, name)) line = name + ", 1";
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
