#include "studio/static_files.hpp"

#include <fstream>
#include <map>
#include <sstream>

#include "studio/api_error.hpp"
#include "studio/task_folder.hpp"

namespace mnemo::studio {

namespace fs = std::filesystem;

namespace {

std::string escape_html(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

StaticFile not_built(const fs::path& web_dir) {
  return {200, "text/html; charset=utf-8",
          "<!doctype html><html><head><meta charset=\"utf-8\"><title>mnemo studio</title></head><body>"
          "<h1>mnemo studio</h1><p>The studio's page is not built: <code>" +
              escape_html(web_dir.string()) +
              "</code> has no <code>index.html</code>. Build the page with CMake (its target builds it into "
              "<code>&lt;build&gt;/studio-web</code>) or pass <code>--web DIR</code>.</p>"
              "<p>The API works without it: see <a href=\"/api/files\">/api/files</a> and docs/studio-api.md.</p>"
              "</body></html>\n"};
}

StaticFile not_found(const std::string& url_path) {
  return {404, "application/json", error_json("no file '" + url_path + "' in the studio's page").dump()};
}

}  // namespace

std::string content_type_of(const fs::path& file) {
  static const std::map<std::string, std::string> types = {
      {".html", "text/html; charset=utf-8"}, {".js", "text/javascript; charset=utf-8"},
      {".mjs", "text/javascript; charset=utf-8"}, {".css", "text/css; charset=utf-8"},
      {".json", "application/json"}, {".map", "application/json"}, {".svg", "image/svg+xml"},
      {".png", "image/png"}, {".jpg", "image/jpeg"}, {".ico", "image/x-icon"}, {".woff", "font/woff"},
      {".woff2", "font/woff2"}, {".ttf", "font/ttf"}, {".txt", "text/plain; charset=utf-8"},
      {".wasm", "application/wasm"}};
  auto it = types.find(file.extension().string());
  return it == types.end() ? "application/octet-stream" : it->second;
}

StaticFile serve_static(const fs::path& web_dir, const std::string& url_path) {
  std::error_code ec;
  fs::path root = fs::canonical(web_dir, ec);
  const bool built = !ec && fs::is_regular_file(root / "index.html", ec);
  if (!built) return url_path == "/" || url_path == "/index.html" ? not_built(web_dir) : not_found(url_path);
  fs::path relative = fs::path(url_path).relative_path();
  for (const fs::path& part : relative)
    if (part == "..") return {403, "application/json", error_json("'" + url_path + "' leads out of the page's folder").dump()};
  fs::path full = fs::weakly_canonical(root / relative, ec);
  if (ec || !path_inside(root, full)) return {403, "application/json", error_json("'" + url_path + "' leads out of the page's folder").dump()};
  if (fs::is_directory(full, ec)) full /= "index.html";
  if (!fs::is_regular_file(full, ec)) return not_found(url_path);
  std::ifstream in(full, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (!in) return {500, "application/json", error_json("cannot read '" + url_path + "'").dump()};
  return {200, content_type_of(full), bytes.str()};
}

}  // namespace mnemo::studio
