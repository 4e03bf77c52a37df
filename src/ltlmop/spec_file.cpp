#include "ltlmop/spec_file.hpp"

#include <filesystem>
#include <optional>
#include <set>
#include <utility>

#include "io/text_file.hpp"
#include "ltlmop/lines.hpp"

namespace mnemo::ltlmop {

namespace {

// Headers LTLMoP writes; only these end the free text of `Spec:` (a sentence is never `Word:`,
// but an unknown `Word:` in the text is more likely a typo in a sentence than a new section).
const std::set<std::string> kKnownHeaders = {"Sensors", "Actions", "Customs", "RegionFile", "CompileOptions",
                                             "RegionMapping", "Spec", "CurrentConfigName"};

class SpecReader {
 public:
  SpecReader(const std::string& path, SpecFile& out) : file_(path), out_(out) {}

  void read(const std::string& text) {
    bool in_spec = false;
    for (const TextLine& line : split_lines(text)) {
      auto section = section_word(line.text);
      auto header = header_word(line.text);
      if (in_spec) {
        if (!section && !(header && kKnownHeaders.count(*header))) {
          out_.spec.push_back({line.number, line.text});
          continue;
        }
        in_spec = false;
      }
      if (section) {
        current_.clear();
      } else if (auto inline_value = header_with_value(line.text)) {
        // `RegionFile: map.regions`: people write the first value on the header's line.
        current_ = inline_value->first;
        value(line, inline_value->second);
      } else if (header) {
        current_ = *header;
        in_spec = current_ == "Spec";
      } else if (is_blank(line.text)) {
        current_.clear();  // a header's values end at the first blank line
      } else if (!is_comment(line.text)) {
        value(line);
      }
    }
  }

 private:
  // `Header: value` for a header whose values are one a line: the header and where its value
  // starts. Not for Spec (a sentence may contain a colon) nor CompileOptions (its values are
  // `key: value` themselves).
  static std::optional<std::pair<std::string, std::size_t>> header_with_value(const std::string& text) {
    std::size_t colon = text.find(':');
    if (colon == std::string::npos) return std::nullopt;
    std::string word = text.substr(0, colon);
    if (word != "Sensors" && word != "Actions" && word != "Customs" && word != "RegionFile") return std::nullopt;
    std::size_t from = text.find_first_not_of(" \t", colon + 1);
    if (from == std::string::npos || text[from] == '#') return std::nullopt;
    return std::pair{word, from};
  }

  // The value starts at `from` in line.text; locations point into the whole line.
  void value(const TextLine& line, std::size_t from = 0) {
    if (current_ == "Sensors") {
      declared(line, from, out_.sensors, true);
    } else if (current_ == "Actions") {
      declared(line, from, out_.actions, true);
    } else if (current_ == "Customs") {
      declared(line, from, out_.customs, false);
    } else if (current_ == "RegionFile") {
      region_file(line, from);
    } else if (current_ == "CompileOptions") {
      compile_option(line);
    } else if (current_ == "RegionMapping") {
      region_mapping(line);
    }
    // Values of other headers (CurrentConfigName, ...) and stray lines outside any header are
    // LTLMoP's business, not the specification's.
  }

  void declared(const TextLine& line, std::size_t from, std::vector<DeclaredProposition>& into, bool with_flag) {
    const std::string& t = line.text;
    std::size_t comma = t.find(',', from);
    if (with_flag && comma == std::string::npos) {
      std::size_t b = t.find_first_not_of(" \t", from);
      throw InputError(at(file_, line, b, trim(t.substr(from)).size()), "expected 'name, 0' or 'name, 1'",
                       {"a " + std::string(current_ == "Sensors" ? "sensor" : "action") +
                        " is declared with its state: 1 = enabled, 0 = disabled"});
    }
    std::string name = trim(with_flag ? t.substr(from, comma - from) : t.substr(from));
    std::size_t name_at = offset_of(t, name, from);
    if (!is_identifier(name)) {
      throw InputError(at(file_, line, name_at, std::max<std::size_t>(1, name.size())),
                       name.empty() ? "missing proposition name" : "'" + name + "' is not a proposition name",
                       {"expected a name of letters, digits and '_', not starting with a digit"});
    }
    bool enabled = true;
    if (with_flag) {
      std::string flag = trim(t.substr(comma + 1));
      std::size_t flag_at = flag.empty() ? comma + 1 : offset_of(t, flag, comma + 1);
      if (flag != "0" && flag != "1") {
        throw InputError(at(file_, line, flag_at, std::max<std::size_t>(1, flag.size())),
                         "expected 0 or 1 after '" + name + ",'", {"1 = enabled, 0 = disabled"});
      }
      enabled = flag == "1";
    }
    SourceLocation where = at(file_, line, name_at, name.size());
    if (!names_.insert(name).second) {
      throw InputError(where, "proposition '" + name + "' is declared twice",
                       {"each sensor, action and custom proposition has one name of its own"});
    }
    into.push_back({name, enabled, where});
  }

  void region_file(const TextLine& line, std::size_t from) {
    std::string name = trim(line.text.substr(from));
    std::size_t b = offset_of(line.text, name, from);
    if (!out_.region_file.empty()) {
      throw InputError(at(file_, line, b, name.size()), "a second region file",
                       {"RegionFile names one file; it was already '" + out_.region_file + "'"});
    }
    out_.region_file = name;
    out_.region_file_where = at(file_, line, b, name.size());
  }

  void compile_option(const TextLine& line) {
    std::size_t colon = line.text.find(':');
    std::string key = colon == std::string::npos ? "" : trim(line.text.substr(0, colon));
    if (key.empty()) {
      std::size_t b = line.text.find_first_not_of(" \t");
      throw InputError(at(file_, line, b, trim(line.text).size()), "expected 'option: value'",
                       {"for example 'use_region_bit_encoding: True'"});
    }
    out_.compile_options[key] = trim(line.text.substr(colon + 1));
    out_.compile_option_where[key] = at(file_, line, offset_of(line.text, key), key.size());
  }

  void region_mapping(const TextLine& line) {
    std::size_t eq = line.text.find('=');
    std::string name = eq == std::string::npos ? "" : trim(line.text.substr(0, eq));
    if (name.empty()) {
      std::size_t b = line.text.find_first_not_of(" \t");
      throw InputError(at(file_, line, b, trim(line.text).size()), "expected 'region = p1, p2, ...'",
                       {"RegionMapping maps each region to its decomposed pieces (the list may be empty)"});
    }
    out_.region_mapping.emplace_back(name, trim(line.text.substr(eq + 1)));
  }

  std::string file_;
  SpecFile& out_;
  std::string current_;           // the header whose values we are reading, "" for none
  std::set<std::string> names_;   // every declared proposition, to refuse duplicates
};

std::vector<std::string> enabled_names(const std::vector<DeclaredProposition>& props) {
  std::vector<std::string> out;
  for (const auto& p : props)
    if (p.enabled) out.push_back(p.name);
  return out;
}

}  // namespace

std::string SpecFile::region_path() const {
  if (region_file.empty()) return "";
  std::filesystem::path file(region_file);
  if (file.is_absolute()) return file.string();
  return (std::filesystem::path(path).parent_path() / file).lexically_normal().string();
}

std::vector<std::string> SpecFile::enabled_sensors() const { return enabled_names(sensors); }
std::vector<std::string> SpecFile::enabled_actions() const { return enabled_names(actions); }

SpecFile parse_spec_file(const std::string& text, const std::string& path) {
  SpecFile out;
  out.path = path;
  SpecReader(path, out).read(text);
  return out;
}

SpecFile read_spec_file(const std::string& path) { return parse_spec_file(read_text_file(path), path); }

}  // namespace mnemo::ltlmop
