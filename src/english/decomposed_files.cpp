#include "english/decomposed_files.hpp"

#include <vector>

#include "decompose/decomposition.hpp"
#include "ltlmop/lines.hpp"

namespace mnemo::english {

namespace {

struct RawLine {
  std::string text;  // without its line end
  std::string end;   // "\n", "\r\n" or "" (the last line without one)
};

std::vector<RawLine> raw_lines(const std::string& text) {
  std::vector<RawLine> out;
  std::size_t from = 0;
  while (from < text.size()) {
    std::size_t nl = text.find('\n', from);
    if (nl == std::string::npos) {
      out.push_back({text.substr(from), ""});
      break;
    }
    std::size_t end = nl > from && text[nl - 1] == '\r' ? nl - 1 : nl;
    out.push_back({text.substr(from, end - from), text.substr(end, nl + 1 - end)});
    from = nl + 1;
  }
  return out;
}

// The mapping's lines with the file's own line end.
std::string with_line_end(const std::string& mapping, const std::string& eol) {
  std::string out;
  for (const RawLine& l : raw_lines(mapping)) out += l.text + eol;
  return out;
}

}  // namespace

std::string with_region_mapping(const std::string& spec_text, const std::string& mapping) {
  std::vector<RawLine> lines = raw_lines(spec_text);
  std::string eol = "\n";
  for (const RawLine& l : lines)
    if (!l.end.empty()) {
      eol = l.end;
      break;
    }
  // The section as LTLMoP's reader finds it: the header, then values up to a blank line or header.
  std::size_t header = lines.size(), spec = lines.size();
  for (std::size_t i = 0; i < lines.size(); ++i) {
    auto word = ltlmop::header_word(lines[i].text);
    if (!word) continue;
    if (*word == "RegionMapping" && header == lines.size()) header = i;
    if (*word == "Spec" && spec == lines.size()) spec = i;
  }
  std::string out;
  auto keep = [&](std::size_t from, std::size_t to) {
    for (std::size_t i = from; i < to; ++i) out += lines[i].text + lines[i].end;
  };
  if (header < lines.size()) {
    std::size_t end = header + 1;
    while (end < lines.size() && !ltlmop::is_blank(lines[end].text) && !ltlmop::header_word(lines[end].text) &&
           !ltlmop::section_word(lines[end].text))
      ++end;
    keep(0, header + 1);
    if (lines[header].end.empty()) out += eol;
    out += with_line_end(mapping, eol);
    keep(end, lines.size());
    return out;
  }
  std::string section = "RegionMapping: # Mapping between region names and their decomposed counterparts" + eol +
                        with_line_end(mapping, eol) + eol;
  keep(0, spec);
  if (spec == lines.size() && !lines.empty() && lines.back().end.empty()) out += eol;
  if (spec == lines.size() && !lines.empty() && !ltlmop::is_blank(lines.back().text)) out += eol;
  out += section;
  keep(spec, lines.size());
  return out;
}

DecomposedFiles decomposed_files(const CompiledTask& task, const std::string& spec_text) {
  return {decompose::decomposed_regions_text(task.decomposition),
          with_region_mapping(spec_text, decompose::region_mapping_text(task.decomposition))};
}

}  // namespace mnemo::english
