#include "ltlmop/region_map.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <functional>
#include <map>
#include <optional>

#include <nlohmann/json.hpp>

#include "io/text_file.hpp"
#include "ltlmop/lines.hpp"
#include "ltlmop/shared_edges.hpp"

namespace mnemo::ltlmop {

namespace {

using nlohmann::json;

std::vector<std::string> split_tabs(const std::string& s) {
  std::vector<std::string> out;
  std::size_t pos = 0;
  while (true) {
    std::size_t end = s.find('\t', pos);
    out.push_back(s.substr(pos, end == std::string::npos ? std::string::npos : end - pos));
    if (end == std::string::npos) break;
    pos = end + 1;
  }
  while (!out.empty() && trim(out.back()).empty()) out.pop_back();  // trailing tabs
  return out;
}

// Offsets (0-based) where each field of a tab-separated line begins.
std::vector<std::size_t> field_offsets(const std::string& s) {
  std::vector<std::size_t> out{0};
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s[i] == '\t') out.push_back(i + 1);
  return out;
}

std::optional<double> parse_number(const std::string& field) {
  std::string t = trim(field);
  double value = 0;
  auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (t.empty() || ec != std::errc() || ptr != t.data() + t.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

bool color_component(double v) { return v >= 0 && v <= 255; }

std::vector<Point> rectangle(double x, double y, double w, double h) {
  return {{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}};
}

// The lines of one section of the file: those after its header, up to the next header.
struct Section {
  TextLine header;
  std::vector<TextLine> lines;
};

class RegionReader {
 public:
  RegionReader(const std::string& path, RegionMap& out) : file_(path), out_(out) {}

  void read(const std::string& text) {
    std::map<std::string, Section> sections;
    std::string current;
    for (const TextLine& line : split_lines(text)) {
      if (auto word = header_word(line.text)) {
        current = *word;
        sections[current].header = line;
      } else if (!current.empty()) {
        sections[current].lines.push_back(line);
      }
    }
    auto regions = sections.find("Regions");
    if (regions == sections.end()) {
      throw InputError(SourceLocation::whole_file(file_), "no 'Regions:' section",
                       {"a region file lists its regions under 'Regions:', as JSON or one tab-separated row each"});
    }
    read_regions(regions->second);
    if (auto it = sections.find("Obstacles"); it != sections.end()) read_obstacles(it->second);
    out_.boundary = out_.find("boundary");
    if (auto it = sections.find("Transitions"); it != sections.end()) {
      read_transitions(it->second);
    } else {
      out_.adjacency = shared_edges(out_.regions);
    }
  }

 private:
  // Values of a section end at its first blank line (JSON excepted).
  static std::vector<TextLine> values(const Section& s) {
    std::vector<TextLine> out;
    for (const TextLine& l : s.lines) {
      if (is_blank(l.text)) break;
      if (!is_comment(l.text)) out.push_back(l);
    }
    return out;
  }

  void read_regions(const Section& s) {
    auto first = std::find_if(s.lines.begin(), s.lines.end(), [](const TextLine& l) { return !is_blank(l.text); });
    if (first != s.lines.end() && trim(first->text).front() == '[') {
      read_json_regions(std::vector<TextLine>(first, s.lines.end()));
    } else {
      for (const TextLine& l : values(s)) read_region_row(l);
    }
  }

  void add_region(Region r, const std::string& what_type) {
    if (r.outline.size() < 3) {
      throw InputError(r.where, "region '" + r.name + "' has " + std::to_string(r.outline.size()) + " point" +
                                    (r.outline.size() == 1 ? "" : "s"),
                       {"a " + what_type + " region needs at least 3 points"});
    }
    int previous = out_.find(r.name);
    if (previous >= 0) {
      throw InputError(r.where, "region '" + r.name + "' is defined twice",
                       {"first defined on line " + std::to_string(out_.regions[previous].where.line)});
    }
    out_.regions.push_back(std::move(r));
  }

  // The older layout: name, type, x, y, width, height, R, G, B, then x1 y1 x2 y2 ... relative to (x, y).
  void read_region_row(const TextLine& line) {
    auto fields = split_tabs(line.text);
    auto offsets = field_offsets(line.text);
    auto field_at = [&](std::size_t i) {
      std::size_t b = i < offsets.size() ? offsets[i] : line.text.size();
      std::size_t len = i < fields.size() ? fields[i].size() : 1;
      return at(file_, line, b, len);
    };
    Region r;
    r.name = trim(fields[0]);
    r.where = field_at(0);
    if (r.name.empty()) throw InputError(r.where, "region without a name", {"each row starts with the region's name"});
    if (fields.size() < 9) {
      throw InputError(field_at(fields.size()), "region row has " + std::to_string(fields.size()) + " fields",
                       {"expected name, poly|rect, x, y, width, height, R, G, B, then the vertices x1, y1, ... "
                        "(separated by tabs)"});
    }
    std::string type = trim(fields[1]);
    if (type != "poly" && type != "rect") {
      throw InputError(field_at(1), "unknown region type '" + type + "'", {"expected 'poly' or 'rect'"});
    }
    std::vector<double> numbers;
    for (std::size_t i = 2; i < fields.size(); ++i) {
      auto n = parse_number(fields[i]);
      if (!n) throw InputError(field_at(i), "expected a number, found '" + trim(fields[i]) + "'");
      numbers.push_back(*n);
    }
    double x = numbers[0], y = numbers[1];
    for (int c = 0; c < 3; ++c) {
      if (!color_component(numbers[4 + c])) {
        throw InputError(field_at(6 + c), "colour component out of range", {"R, G and B are 0 ... 255"});
      }
      r.color[c] = static_cast<int>(numbers[4 + c]);
    }
    if (type == "rect") {
      r.outline = rectangle(x, y, numbers[2], numbers[3]);
    } else {
      if ((numbers.size() - 7) % 2 != 0) {
        throw InputError(field_at(fields.size() - 1), "odd number of vertex coordinates in region '" + r.name + "'",
                         {"vertices are pairs x, y"});
      }
      for (std::size_t i = 7; i + 1 < numbers.size(); i += 2) r.outline.push_back({x + numbers[i], y + numbers[i + 1]});
    }
    add_region(std::move(r), type);
  }

  // LTLMoP's JSON layout, which may span many lines: errors are mapped back to them.
  void read_json_regions(const std::vector<TextLine>& lines) {
    std::string text;
    std::vector<std::size_t> starts;
    for (const TextLine& l : lines) {
      starts.push_back(text.size());
      text += l.text + '\n';
    }
    auto location_of = [&](std::size_t offset, std::size_t length) {
      std::size_t i = std::upper_bound(starts.begin(), starts.end(), offset) - starts.begin() - 1;
      return at(file_, lines[i], std::min(offset - starts[i], lines[i].text.size()), length);
    };
    json doc;
    try {
      doc = json::parse(text);
    } catch (const json::parse_error& e) {
      std::size_t offset = e.byte == 0 ? 0 : std::min<std::size_t>(e.byte - 1, text.size() - 1);
      // nlohmann says "[json.exception.parse_error.101] parse error at line L, column C: why";
      // the place is ours to give (in the file, not in the JSON), the why is worth keeping.
      std::string what = e.what();
      std::size_t column = what.find("column ");
      std::size_t colon = what.find(": ", column == std::string::npos ? 0 : column);
      throw InputError(location_of(offset, 1), "malformed JSON in 'Regions:'",
                       {colon == std::string::npos ? what : what.substr(colon + 2)});
    }
    if (!doc.is_array()) throw InputError(location_of(0, 1), "expected a JSON array of regions");
    std::size_t search_from = 0;
    for (const json& entry : doc) {
      // nlohmann keeps no positions: find this region's "name" in the text, after the previous one.
      std::size_t name_at = text.find("\"name\"", search_from);
      SourceLocation where = location_of(name_at == std::string::npos ? search_from : name_at, 6);
      if (name_at != std::string::npos) search_from = name_at + 6;
      std::string type = entry.is_object() && entry.contains("type") && entry["type"].is_string()
                             ? entry["type"].get<std::string>()
                             : "poly";
      // A field's own place, for errors about it: its key between this "name" and the next.
      std::size_t span_end = name_at == std::string::npos ? text.size() : text.find("\"name\"", name_at + 6);
      if (span_end == std::string::npos) span_end = text.size();
      auto at_key = [&, span_begin = name_at](const std::string& key) {
        std::string quoted = "\"" + key + "\"";
        std::size_t k = span_begin == std::string::npos ? std::string::npos : text.find(quoted, span_begin);
        return k == std::string::npos || k >= span_end ? where : location_of(k, quoted.size());
      };
      try {
        add_region(json_region(entry, where, at_key), type);
      } catch (const json::exception& e) {  // a value of an unexpected kind the checks above missed
        throw InputError(where, "malformed region", {e.what()});
      }
    }
  }

  Region json_region(const json& entry, const SourceLocation& where,
                     const std::function<SourceLocation(const std::string&)>& at_key) {
    auto fail = [&](const std::string& message, const std::string& note, const std::string& key = "") -> InputError {
      return InputError(key.empty() ? where : at_key(key), message, {note});
    };
    if (!entry.is_object()) throw fail("expected a region object", "each region is {\"name\": ..., \"type\": ...}");
    auto number_pair = [&](const json& j, const std::string& what, const std::string& key) {
      if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number() ||
          !std::isfinite(j[0].get<double>()) || !std::isfinite(j[1].get<double>()))
        throw fail("expected " + what + " as [x, y]", "found " + j.dump(), key);
      return Point{j[0].get<double>(), j[1].get<double>()};
    };
    Region r;
    r.where = where;
    if (!entry.contains("name") || !entry["name"].is_string() || entry["name"].get<std::string>().empty())
      throw fail("region without a name", "every region has \"name\": \"...\"");
    r.name = entry["name"].get<std::string>();
    std::string type = entry.contains("type") && entry["type"].is_string() ? entry["type"].get<std::string>() : "";
    if (type != "poly" && type != "rect")
      throw fail("region '" + r.name + "' has unknown type '" + type + "'", "expected \"type\": \"poly\" or \"rect\"", "type");
    if (!entry.contains("position")) throw fail("region '" + r.name + "' has no position", "expected \"position\": [x, y]");
    Point pos = number_pair(entry["position"], "position", "position");
    if (entry.contains("color")) {
      const json& c = entry["color"];
      bool ok = c.is_array() && c.size() == 3;
      for (std::size_t i = 0; ok && i < 3; ++i) ok = c[i].is_number() && color_component(c[i].get<double>());
      if (!ok) throw fail("region '" + r.name + "' has a malformed color", "expected \"color\": [R, G, B], each 0 ... 255", "color");
      for (int i = 0; i < 3; ++i) r.color[i] = static_cast<int>(c[i].get<double>());
    }
    auto points = [&](const json& list, const std::string& what, const std::string& key) {
      if (!list.is_array()) throw fail("expected " + what + " as a list of [x, y]", "found " + list.dump(), key);
      std::vector<Point> out;
      for (const json& p : list) {
        Point q = number_pair(p, "a point of " + what, key);
        out.push_back({pos.x + q.x, pos.y + q.y});  // LTLMoP stores points relative to the position
      }
      return out;
    };
    if (type == "rect") {
      if (!entry.contains("size")) throw fail("rectangle '" + r.name + "' has no size", "expected \"size\": [w, h]");
      Point size = number_pair(entry["size"], "size", "size");
      r.outline = rectangle(pos.x, pos.y, size.x, size.y);
    } else {
      if (!entry.contains("points")) throw fail("polygon '" + r.name + "' has no points", "expected \"points\": [[x, y], ...]");
      r.outline = points(entry["points"], "points", "points");
    }
    if (entry.contains("holeList")) {
      if (!entry["holeList"].is_array())
        throw fail("expected holeList as a list of point lists", "found " + entry["holeList"].dump(), "holeList");
      for (const json& hole : entry["holeList"]) r.holes.push_back(points(hole, "a hole", "holeList"));
    }
    return r;
  }

  void read_obstacles(const Section& s) {
    for (const TextLine& l : values(s)) {
      std::string name = trim(l.text);
      int i = out_.find(name);
      if (i < 0) throw unknown_region(l, name, 0);
      out_.regions[i].obstacle = true;
    }
  }

  InputError unknown_region(const TextLine& line, const std::string& name, std::size_t from) {
    std::vector<std::string> known;
    for (const auto& r : out_.regions) known.push_back(r.name);
    std::vector<std::string> notes;
    if (auto close = closest_name(name, known); !close.empty()) notes.push_back("did you mean '" + close + "'?");
    return InputError(at(file_, line, offset_of(line.text, name, from), name.size()), "unknown region '" + name + "'",
                      notes);
  }

  // `R1 R2 x1 y1 x2 y2 ...`: the faces LTLMoP computed. Pairs with the boundary or an obstacle are
  // kept, as every pair is: the encoding decides which regions are propositions.
  void read_transitions(const Section& s) {
    std::map<std::pair<int, int>, std::size_t> index;
    for (const TextLine& l : values(s)) {
      auto fields = split_tabs(l.text);
      auto offsets = field_offsets(l.text);
      if (fields.size() < 2) {
        throw InputError(at(file_, l, 0, l.text.size()), "expected 'region1, region2, faces...' (separated by tabs)");
      }
      int ends[2];
      for (int k = 0; k < 2; ++k) {
        std::string name = trim(fields[k]);
        ends[k] = out_.find(name);
        if (ends[k] < 0) throw unknown_region(l, name, offsets[k]);
      }
      std::vector<double> numbers;
      for (std::size_t i = 2; i < fields.size(); ++i) {
        auto n = parse_number(fields[i]);
        if (!n) {
          throw InputError(at(file_, l, offsets[i], fields[i].size()),
                           "expected a number, found '" + trim(fields[i]) + "'");
        }
        numbers.push_back(*n);
      }
      if (numbers.size() % 4 != 0) {
        throw InputError(at(file_, l, offsets.back(), fields.back().size()),
                         "faces need 4 numbers each, found " + std::to_string(numbers.size()),
                         {"each face is x1, y1, x2, y2"});
      }
      if (ends[0] == ends[1]) {
        throw InputError(at(file_, l, 0, l.text.size()), "region '" + trim(fields[0]) + "' is adjacent to itself");
      }
      auto key = std::minmax(ends[0], ends[1]);
      auto [it, fresh] = index.emplace(key, out_.adjacency.size());
      if (fresh) out_.adjacency.push_back({key.first, key.second, {}});
      auto& faces = out_.adjacency[it->second].faces;
      for (std::size_t i = 0; i < numbers.size(); i += 4)
        faces.push_back({{numbers[i], numbers[i + 1]}, {numbers[i + 2], numbers[i + 3]}});
    }
    std::sort(out_.adjacency.begin(), out_.adjacency.end(),
              [](const auto& a, const auto& b) { return std::pair(a.first, a.second) < std::pair(b.first, b.second); });
  }

  std::string file_;
  RegionMap& out_;
};

}  // namespace

std::vector<int> RegionMap::proposition_regions() const {
  std::vector<int> out;
  for (int i = 0; i < static_cast<int>(regions.size()); ++i)
    if (i != boundary && !regions[i].obstacle) out.push_back(i);
  return out;
}

int RegionMap::find(const std::string& name) const {
  for (int i = 0; i < static_cast<int>(regions.size()); ++i)
    if (regions[i].name == name) return i;
  return -1;
}

bool RegionMap::adjacent(int a, int b) const {
  auto key = std::minmax(a, b);
  return std::any_of(adjacency.begin(), adjacency.end(),
                     [&](const Adjacency& adj) { return adj.first == key.first && adj.second == key.second; });
}

RegionMap parse_region_map(const std::string& text, const std::string& path) {
  RegionMap out;
  out.path = path;
  RegionReader(path, out).read(text);
  return out;
}

RegionMap read_region_map(const std::string& path) { return parse_region_map(read_text_file(path), path); }

}  // namespace mnemo::ltlmop
