// The page's built files (Vite's output in <build>/studio-web), served at `/`.
//
// Only files inside the web folder (canonical paths; `..` refused), `/` and folders mean their
// index.html, never a listing; the content type follows the extension. When the page was not built,
// `/` answers a short HTML page saying so (the API works without it).
#pragma once

#include <filesystem>
#include <string>

namespace mnemo::studio {

struct StaticFile {
  int status = 200;
  std::string content_type;
  std::string body;
};

StaticFile serve_static(const std::filesystem::path& web_dir, const std::string& url_path);
std::string content_type_of(const std::filesystem::path& file);

}  // namespace mnemo::studio
