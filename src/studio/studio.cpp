#include "studio/studio.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cstdio>
#include <string>

#include "ltlmop/region_map.hpp"
#include "ltlmop/shared_edges.hpp"
#include "studio/api_error.hpp"
#include "studio/compile_view.hpp"
#include "studio/static_files.hpp"

namespace mnemo::studio {

using nlohmann::json;

namespace {

// Files may hold bytes that are not UTF-8: they are answered with U+FFFD rather than failing.
HttpAnswer json_answer(const json& j, int status = 200) {
  return {status, "application/json", j.dump(-1, ' ', false, json::error_handler_t::replace), {}};
}

json parse_body(const std::string& body) {
  try {
    return json::parse(body);
  } catch (const json::parse_error& e) {
    throw ApiError(400, fmt::format("malformed JSON in the request body at byte {}: {}", e.byte, e.what()));
  }
}

const json& field(const json& body, const char* name) {
  if (!body.is_object()) throw ApiError(400, "the request body must be a JSON object");
  auto it = body.find(name);
  if (it == body.end()) throw ApiError(400, fmt::format("the request has no '{}'", name));
  return *it;
}

std::string string_field(const json& body, const char* name) {
  const json& j = field(body, name);
  if (!j.is_string()) throw ApiError(400, fmt::format("'{}' must be a string", name));
  return j.get<std::string>();
}

std::string query_path(const std::map<std::string, std::string>& query) {
  auto it = query.find("path");
  if (it == query.end()) throw ApiError(400, "the request has no 'path' parameter (?path=...)");
  return it->second;
}

// One region of PUT /api/regions: {"name", "color": "#rrggbb", "points": [[x, y], ...]}.
ltlmop::Region region_of(const json& j, std::size_t index) {
  std::string where = fmt::format("regions[{}]", index);
  if (!j.is_object()) throw ApiError(400, where + " must be an object");
  ltlmop::Region r;
  r.name = string_field(j, "name");
  if (r.name.empty()) throw ApiError(400, where + ".name is empty");
  for (char c : r.name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
      throw ApiError(400, fmt::format("{}.name '{}' is not a proposition name (letters, digits and _)", where, r.name));
  if (auto c = j.find("color"); c != j.end()) {
    std::string text = c->is_string() ? c->get<std::string>() : "";
    unsigned rgb = 0;
    if (text.size() != 7 || text[0] != '#' || std::sscanf(text.c_str() + 1, "%6x", &rgb) != 1)
      throw ApiError(400, where + ".color must be \"#rrggbb\"");
    r.color = {static_cast<int>(rgb >> 16), static_cast<int>((rgb >> 8) & 255), static_cast<int>(rgb & 255)};
  }
  const json& points = field(j, "points");
  if (!points.is_array() || points.size() < 3) throw ApiError(400, where + ".points must be a list of at least 3 [x, y]");
  for (const json& p : points) {
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
      throw ApiError(400, where + ".points must hold [x, y] pairs of numbers");
    r.outline.push_back({p[0].get<double>(), p[1].get<double>()});
  }
  r.obstacle = j.value("obstacle", false);
  return r;
}

std::string regions_text(const json& body) {
  const json& list = field(body, "regions");
  if (!list.is_array()) throw ApiError(400, "'regions' must be a list");
  ltlmop::RegionMap map;
  for (std::size_t i = 0; i < list.size(); ++i) {
    map.regions.push_back(region_of(list[i], i));
    for (std::size_t k = 0; k + 1 < map.regions.size(); ++k)
      if (map.regions[k].name == map.regions.back().name)
        throw ApiError(400, fmt::format("regions[{}]: a second region named '{}'", i, map.regions.back().name));
    if (map.regions.back().name == "boundary") map.boundary = static_cast<int>(i);
  }
  map.adjacency = ltlmop::shared_edges(map.regions);
  return ltlmop::write_region_map(map);
}

}  // namespace

std::string url_decode(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '+') {
      out += ' ';
    } else if (text[i] == '%') {
      auto hex = [](char c) { return std::isxdigit(static_cast<unsigned char>(c)) != 0; };
      if (i + 2 >= text.size() || !hex(text[i + 1]) || !hex(text[i + 2]))
        throw ApiError(400, "malformed %-escape in the request's address");
      unsigned value = static_cast<unsigned>(std::stoul(text.substr(i + 1, 2), nullptr, 16));
      out += static_cast<char>(value);
      i += 2;
    } else {
      out += text[i];
    }
  }
  return out;
}

Studio::Studio(const StudioOptions& options)
    : folder_(options.folder), web_dir_(options.web_dir), jobs_(options.limits), runs_(folder_, options.limits) {}

Studio::~Studio() { shutdown(); }

void Studio::shutdown() {
  jobs_.cancel_all();
  runs_.end_all("the studio is stopping");
}

HttpAnswer Studio::handle(const HttpCall& call) {
  try {
    std::string target = call.target;
    std::size_t q = target.find('?');
    std::string path = url_decode(target.substr(0, q));
    std::map<std::string, std::string> query;
    if (q != std::string::npos) {
      std::string rest = target.substr(q + 1);
      std::size_t begin = 0;
      while (begin <= rest.size()) {
        std::size_t end = rest.find('&', begin);
        if (end == std::string::npos) end = rest.size();
        std::string pair = rest.substr(begin, end - begin);
        std::size_t eq = pair.find('=');
        if (!pair.empty()) query[url_decode(pair.substr(0, eq))] = eq == std::string::npos ? "" : url_decode(pair.substr(eq + 1));
        begin = end + 1;
      }
    }
    return route(call.method, path, query, call.body);
  } catch (...) {
    ErrorAnswer e = current_error_answer();
    return json_answer(e.body, e.status);
  }
}

HttpAnswer Studio::route(const std::string& method, const std::string& path,
                         const std::map<std::string, std::string>& query, const std::string& body) {
  auto is = [&](const char* m, const char* p) { return method == m && path == p; };
  auto wrong_method = [&](const char* allowed) {
    return json_answer(error_json(fmt::format("{} {} is not part of the API (allowed: {})", method, path, allowed)), 405);
  };
  if (!path.starts_with("/api/")) {
    if (method != "GET" && method != "HEAD") return wrong_method("GET");
    return static_file(path);
  }
  if (path == "/api/files") {
    if (method != "GET") return wrong_method("GET");
    FolderListing l = folder_.list();
    return json_answer({{"root", l.root}, {"specs", l.specs}, {"regions", l.regions}, {"scenarios", l.scenarios},
                        {"robots", l.robots}});
  }
  if (path == "/api/file") {
    if (method == "GET") {
      std::string p = query_path(query);
      return json_answer({{"path", p}, {"text", folder_.read(p)}});
    }
    if (method != "PUT") return wrong_method("GET, PUT");
    json j = parse_body(body);
    std::string p = string_field(j, "path"), text = string_field(j, "text");
    bool create = false;
    if (auto it = j.find("create"); it != j.end()) {
      if (!it->is_boolean()) throw ApiError(400, "'create' must be true or false");
      create = it->get<bool>();
    }
    return json_answer({{"path", p}, {"bytes", folder_.write(p, text, create)}});
  }
  if (is("POST", "/api/compile")) return json_answer(compile_answer(folder_, task_request(parse_body(body))));
  if (path == "/api/regions") {
    if (method == "GET") {
      std::string p = query_path(query);
      json out = map_json(ltlmop::parse_region_map(folder_.read(p), p));
      out["path"] = p;
      return json_answer(out);
    }
    if (method != "PUT") return wrong_method("GET, PUT");
    json j = parse_body(body);
    std::string p = string_field(j, "path");
    std::string text = regions_text(j);
    ltlmop::parse_region_map(text, p);  // what is written must read back
    return json_answer({{"path", p}, {"bytes", folder_.write(p, text, false)}});
  }
  if (is("POST", "/api/synthesize")) {
    TaskRequest request = task_request(parse_body(body));
    compile_request(folder_, request);  // a task that does not compile is a located 400 at once
    return json_answer({{"job", jobs_.start(folder_, request)}});
  }
  if (path.starts_with("/api/jobs/")) {
    std::string id = path.substr(10);
    if (method == "GET") return json_answer(jobs_.status(id));
    if (method == "DELETE") return json_answer(jobs_.cancel(id));
    return wrong_method("GET, DELETE");
  }
  if (is("POST", "/api/runs")) return json_answer(runs_.create(parse_body(body)));
  if (path.starts_with("/api/runs/")) {
    std::string rest = path.substr(10);
    std::size_t slash = rest.find('/');
    std::string id = rest.substr(0, slash);
    if (slash == std::string::npos) {
      if (method == "DELETE") return json_answer(runs_.remove(id));
      if (method == "GET") return json_answer(runs_.status(id));
      return wrong_method("GET, DELETE");
    }
    if (method != "GET") return wrong_method("GET");
    std::string file = rest.substr(slash + 1);
    Download d = runs_.download(id, file);
    return {200, d.content_type, std::move(d.text), file};
  }
  throw ApiError(404, "no such API endpoint: " + method + " " + path, {});
}

HttpAnswer Studio::static_file(const std::string& path) const {
  StaticFile f = serve_static(web_dir_, path);
  return {f.status, f.content_type, std::move(f.body), {}};
}

}  // namespace mnemo::studio
