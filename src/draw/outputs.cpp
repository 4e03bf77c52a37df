#include "draw/outputs.hpp"

#include <filesystem>
#include <system_error>

#include "diag/diagnostic.hpp"
#include "draw/map_svg.hpp"
#include "draw/timeline_svg.hpp"
#include "io/text_file.hpp"
#include "sim/report.hpp"

namespace mnemo::draw {

namespace {

std::vector<std::string> write_all(const std::string& dir, const sim::SimulationResult& result, const ltlmop::RegionMap& map,
                                   const std::string& map_picture) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(SourceLocation::whole_file(dir), "cannot create the output folder: " + ec.message());
  const std::filesystem::path d(dir);
  std::vector<std::string> written;
  auto put = [&](const char* name, const std::string& content) {
    std::string path = (d / name).string();
    write_text_file(path, content);
    written.push_back(path);
  };
  put("trace.jsonl", sim::trace_jsonl(result, map));
  put("summary.json", sim::summary_json(result, map));
  put("map.svg", map_picture);
  put("timeline.svg", timeline_svg(result, map));
  return written;
}

}  // namespace

std::vector<std::string> write_simulation_outputs(const std::string& dir, const sim::SimulationResult& result,
                                                  const ltlmop::RegionMap& map) {
  return write_all(dir, result, map, map_svg(map, result));
}

std::vector<std::string> write_simulation_outputs(const std::string& dir, const sim::SimulationResult& result,
                                                  const decompose::Decomposition& d) {
  return write_all(dir, result, d.pieces, map_svg(d, result));
}

}  // namespace mnemo::draw
