#include "studio/compile_view.hpp"

#include <filesystem>

#include <fmt/format.h>

#include "english/explain.hpp"
#include "ltlmop/region_map.hpp"
#include "studio/api_error.hpp"

namespace mnemo::studio {

using nlohmann::json;

namespace {

std::string string_field(const json& body, const char* name) {
  auto it = body.find(name);
  if (it == body.end()) throw ApiError(400, fmt::format("the request has no '{}'", name));
  if (!it->is_string()) throw ApiError(400, fmt::format("'{}' must be a string", name));
  return it->get<std::string>();
}

json points_json(const std::vector<ltlmop::Point>& points) {
  json out = json::array();
  for (const auto& p : points) out.push_back({p.x, p.y});
  return out;
}

std::string color_text(const std::array<int, 3>& c) { return fmt::format("#{:02x}{:02x}{:02x}", c[0], c[1], c[2]); }

// The region file as the task names it, relative to the folder: RegionFile: is relative to the
// .spec's own folder (ltlmop/spec_file.hpp).
std::string region_path_of(const std::string& spec_path, const std::string& region_file) {
  std::filesystem::path p = std::filesystem::path(spec_path).parent_path() / region_file;
  return p.lexically_normal().generic_string();
}

TaskSources read_sources(const TaskFolder& folder, const TaskRequest& request) {
  folder.resolve(request.path);  // the spec itself must lie inside, even if not yet saved
  TaskSources sources{ltlmop::parse_spec_file(request.text, request.path), std::nullopt};
  const ltlmop::SpecFile& file = sources.file;
  if (request.regions_text) {
    std::string name = file.region_file.empty() ? "regions" : region_path_of(request.path, file.region_file);
    sources.map = ltlmop::parse_region_map(*request.regions_text, name);
    return sources;
  }
  if (file.region_file.empty())
    throw InputError(SourceLocation::whole_file(request.path), "the task names no region file",
                     {"add a 'RegionFile:' header followed by the .regions file's relative path"});
  std::string relative = region_path_of(request.path, file.region_file);
  std::filesystem::path full;
  try {
    full = folder.resolve(relative, "RegionFile");
  } catch (const ApiError& e) {
    if (e.status() != 403) throw;
    throw InputError(file.region_file_where, "region file '" + file.region_file + "' is outside the studio's folder",
                     {"the studio reads only files inside " + folder.root().string()});
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(full, ec))
    throw InputError(file.region_file_where, "region file '" + file.region_file + "' does not exist",
                     {"looked for " + relative, "RegionFile: is relative to the .spec file's folder"});
  sources.map = ltlmop::parse_region_map(folder.read(relative), relative);
  return sources;
}

json settings_json(const ltlmop::SpecFile& file) {
  auto declared = [](const std::vector<ltlmop::DeclaredProposition>& list) {
    json out = json::array();
    for (const auto& p : list) out.push_back({{"name", p.name}, {"enabled", p.enabled}});
    return out;
  };
  json customs = json::array();
  for (const auto& c : file.customs) customs.push_back(c.name);
  json options = json::object();
  for (const auto& [key, value] : file.compile_options) options[key] = value;
  return {{"sensors", declared(file.sensors)}, {"actions", declared(file.actions)}, {"customs", customs},
          {"region_file", file.region_file}, {"compile_options", options}};
}

json names_json(const ltlmop::SpecFile& file, const ltlmop::RegionMap* map, const english::CompiledTask* task) {
  json regions = json::array();
  if (map)
    for (int r : map->proposition_regions()) regions.push_back(map->regions[static_cast<std::size_t>(r)].name);
  if (task && task->decomposition.find("others") >= 0) regions.push_back("others");
  json customs = json::array();
  for (const auto& c : file.customs) customs.push_back(c.name);
  json memory = json::array();
  if (task)
    for (const auto& m : task->memories) memory.push_back(m.name);
  return {{"regions", regions}, {"sensors", file.enabled_sensors()}, {"actions", file.enabled_actions()},
          {"customs", customs}, {"memory", memory}};
}

}  // namespace

TaskRequest task_request(const json& body) {
  if (!body.is_object()) throw ApiError(400, "the request body must be a JSON object");
  TaskRequest r;
  r.path = string_field(body, "path");
  r.text = string_field(body, "text");
  if (auto it = body.find("regions_text"); it != body.end() && !it->is_null()) {
    if (!it->is_string()) throw ApiError(400, "'regions_text' must be a string");
    r.regions_text = it->get<std::string>();
  }
  if (auto it = body.find("stay_there"); it != body.end()) {
    if (!it->is_boolean()) throw ApiError(400, "'stay_there' must be true or false");
    r.stay_there = it->get<bool>();
  }
  if (auto it = body.find("strategy"); it != body.end() && !it->is_null()) {
    std::optional<StrategyKind> kind = it->is_string() ? parse_strategy_kind(it->get<std::string>()) : std::nullopt;
    if (!kind) throw ApiError(400, "'strategy' must be \"eager\" or \"standard\" (docs/strategies.md)");
    r.strategy = *kind;
  }
  return r;
}

english::CompiledTask compile_request(const TaskFolder& folder, const TaskRequest& request) {
  TaskSources sources = read_sources(folder, request);
  english::CompileOptions options;
  options.stay_there = request.stay_there;
  return english::compile_spec(sources.file, *sources.map, options);
}

json map_json(const ltlmop::RegionMap& map) {
  json regions = json::array(), obstacles = json::array(), boundary = json::array();
  for (std::size_t i = 0; i < map.regions.size(); ++i) {
    const ltlmop::Region& r = map.regions[i];
    json one = {{"name", r.name}, {"color", color_text(r.color)}, {"points", points_json(r.outline)}};
    if (!r.holes.empty()) {
      json holes = json::array();
      for (const auto& h : r.holes) holes.push_back(points_json(h));
      one["holes"] = holes;
    }
    if (static_cast<int>(i) == map.boundary)
      boundary = points_json(r.outline);
    else if (r.obstacle)
      obstacles.push_back(one);
    else
      regions.push_back(one);
  }
  return {{"regions", regions}, {"obstacles", obstacles}, {"boundary", boundary}};
}

json map_json(const decompose::Decomposition& d) {
  json out = map_json(d.original);
  json pieces = json::array(), locatives = json::array();
  for (int k = 0; k < d.piece_count(); ++k) {
    const ltlmop::Region& piece = d.pieces.regions[static_cast<std::size_t>(d.piece_region[static_cast<std::size_t>(k)])];
    json names = json::array();
    for (int n : d.covered_by[static_cast<std::size_t>(k)]) names.push_back(d.names[static_cast<std::size_t>(n)].text);
    pieces.push_back({{"label", piece.name}, {"names", names}, {"points", points_json(piece.outline)}});
  }
  // A locative's area is the union of its pieces: each piece's outline (`polygons`), and the
  // largest of them as `points` for a page that draws one outline.
  for (const auto& name : d.names) {
    if (!name.locative) continue;
    json polygons = json::array();
    std::size_t largest = 0, most = 0;
    for (int k : name.pieces) {
      const auto& outline = d.pieces.regions[static_cast<std::size_t>(d.piece_region[static_cast<std::size_t>(k)])].outline;
      if (outline.size() > most) most = outline.size(), largest = polygons.size();
      polygons.push_back(points_json(outline));
    }
    locatives.push_back({{"label", name.text}, {"pieces", name.pieces},
                         {"points", polygons.empty() ? json::array() : polygons[largest]}, {"polygons", polygons}});
  }
  out["pieces"] = pieces;
  out["locatives"] = locatives;
  return out;
}

json sentences_json(const english::CompiledTask& task) {
  const std::vector<std::string> shown = english::shown_names(task);
  int stay_var = -1;
  for (std::size_t i = 0; i < task.task_names.size(); ++i)
    if (task.task_names[i] == "stay_there") stay_var = static_cast<int>(i);
  json out = json::array();
  for (std::size_t s = 0; s < task.sentences.size(); ++s) {
    const english::CompiledSentence& sentence = task.sentences[s];
    json formulas = json::array(), stays = json::array(), memory = json::array();
    for (const auto& r : sentence.requirements) {
      bool stay = false;
      for_each_atom(r.formula, [&](int var, bool) { stay = stay || var == stay_var; });
      std::string words = english::requirement_words(r, shown);
      if (stay) stays.push_back(words);
      else formulas.push_back({{"part", english::part_description(r.part)}, {"ltl", words}});
    }
    for (const auto& m : task.memories)
      if (m.sentence == static_cast<int>(s)) memory.push_back({{"name", m.name}, {"remembers", english::memory_words(task, m)}});
    out.push_back({{"line", sentence.where.line}, {"column", sentence.where.column}, {"text", sentence.text},
                   {"form", english::form_words(sentence.form)}, {"formulas", formulas}, {"memory", memory},
                   {"stay_there", stays}});
  }
  return out;
}

json compile_answer(const TaskFolder& folder, const TaskRequest& request) {
  json answer = {{"ok", true}, {"diagnostics", json::array()}};
  std::optional<TaskSources> sources;
  try {
    sources = read_sources(folder, request);
    english::CompileOptions options;
    options.stay_there = request.stay_there;
    english::CompiledTask task = english::compile_spec(sources->file, *sources->map, options);
    for (const Diagnostic& w : task.warnings) answer["diagnostics"].push_back(diagnostic_json(w));
    answer["settings"] = settings_json(task.file);
    answer["names"] = names_json(task.file, &task.decomposition.original, &task);
    answer["sentences"] = sentences_json(task);
    answer["map"] = map_json(task.decomposition);
    return answer;
  } catch (const InputError& e) {
    answer["ok"] = false;
    answer["diagnostics"].push_back(diagnostic_json(e.diagnostic()));
  }
  // Bad input: as much as could be read, so that the page keeps its forms and map.
  if (!sources) {
    try {
      sources = TaskSources{ltlmop::parse_spec_file(request.text, request.path), std::nullopt};
    } catch (const InputError&) {
    }
  }
  if (sources) {
    answer["settings"] = settings_json(sources->file);
    answer["names"] = names_json(sources->file, sources->map ? &*sources->map : nullptr, nullptr);
    if (sources->map) answer["map"] = map_json(*sources->map);
  }
  answer["sentences"] = json::array();
  return answer;
}

}  // namespace mnemo::studio
