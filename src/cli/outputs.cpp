#include "cli/outputs.hpp"

#include <filesystem>

#include <unistd.h>

#include "diag/diagnostic.hpp"
#include "io/text_file.hpp"

namespace mnemo::cli {

void check_writable(const std::string& path) {
  if (path.empty() || path == "-") return;
  namespace fs = std::filesystem;
  fs::path p(path);
  fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  std::error_code ec;
  if (fs::is_directory(p, ec)) throw InputError(SourceLocation::whole_file(path), "cannot write file: it is a directory");
  if (!fs::is_directory(dir, ec))
    throw InputError(SourceLocation::whole_file(path), "cannot write file: folder '" + dir.string() + "' does not exist");
  if (::access(dir.c_str(), W_OK) != 0)
    throw InputError(SourceLocation::whole_file(path), "cannot write file: folder '" + dir.string() + "' is not writable");
}

void write_all(const std::vector<Output>& outputs) {
  std::vector<std::string> created;
  try {
    for (const Output& out : outputs) {
      if (out.path == "-") continue;
      bool existed = std::filesystem::exists(out.path);
      write_text_file(out.path, out.content);
      if (!existed) created.push_back(out.path);
    }
  } catch (...) {
    for (const std::string& path : created) std::filesystem::remove(path);
    throw;
  }
}

}  // namespace mnemo::cli
