#include "studio/task_folder.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <system_error>

#include "diag/diagnostic.hpp"
#include "io/text_file.hpp"
#include "studio/api_error.hpp"

namespace mnemo::studio {

namespace fs = std::filesystem;

namespace {

// Listing stops here: FOLDER is a folder of tasks, not a home directory to crawl.
constexpr std::size_t kMaxListed = 20000;

}  // namespace

bool path_inside(const fs::path& root, const fs::path& p) {
  auto r = root.begin(), q = p.begin();
  for (; r != root.end(); ++r, ++q)
    if (q == p.end() || *r != *q) return false;
  return true;
}

TaskFolder::TaskFolder(const fs::path& root) {
  std::error_code ec;
  root_ = fs::canonical(root, ec);
  if (ec || !fs::is_directory(root_)) throw std::runtime_error("'" + root.string() + "' is not a folder");
}

fs::path TaskFolder::resolve(const std::string& relative, const std::string& what) const {
  if (relative.empty()) throw ApiError(400, "'" + what + "' is empty");
  if (relative.find('\0') != std::string::npos) throw ApiError(400, "'" + what + "' contains a NUL character");
  fs::path given(relative);
  if (given.is_absolute() || relative.front() == '/')
    throw ApiError(403, "'" + relative + "' is an absolute path; paths are relative to the studio's folder");
  for (const fs::path& part : given)
    if (part == "..") throw ApiError(403, "'" + relative + "' leads out of the studio's folder ('..')");
  std::error_code ec;
  fs::path full = fs::weakly_canonical(root_ / given, ec);
  if (ec) throw ApiError(400, "'" + relative + "': " + ec.message());
  if (!path_inside(root_, full))
    throw ApiError(403, "'" + relative + "' leads out of the studio's folder (a symbolic link)");
  return full;
}

namespace {

// A ROBOT.json names its transport (docs/robots.md); a scenario never has that key. Small files only:
// the listing reads each .json.
bool is_robot_file(const fs::path& p) {
  std::error_code ec;
  if (fs::file_size(p, ec) > (64u << 10) || ec) return false;
  std::ifstream in(p, std::ios::binary);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  return j.is_object() && j.contains("transport");
}

}  // namespace

FolderListing TaskFolder::list() const {
  FolderListing out;
  out.root = root_.filename().string();
  std::error_code ec;
  fs::recursive_directory_iterator it(root_, fs::directory_options::skip_permission_denied, ec), end;
  std::size_t seen = 0;
  for (; !ec && it != end && seen < kMaxListed; it.increment(ec), ++seen) {
    const fs::path& p = it->path();
    if (p.filename().string().starts_with(".")) {  // .git, editors' swap files
      if (it->is_directory(ec)) it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file(ec)) continue;
    std::error_code canonical_ec;
    if (!path_inside(root_, fs::canonical(p, canonical_ec)) || canonical_ec) continue;  // a link out
    std::string relative = p.lexically_relative(root_).generic_string();
    std::string extension = p.extension().string();
    if (extension == ".spec") out.specs.push_back(relative);
    else if (extension == ".regions") out.regions.push_back(relative);
    else if (extension == ".json") (is_robot_file(p) ? out.robots : out.scenarios).push_back(relative);
  }
  for (auto* list : {&out.specs, &out.regions, &out.scenarios, &out.robots}) std::sort(list->begin(), list->end());
  return out;
}

std::string TaskFolder::read(const std::string& relative) const {
  fs::path full = resolve(relative);
  std::error_code ec;
  if (!fs::exists(full, ec)) throw ApiError(404, "'" + relative + "' does not exist");
  if (!fs::is_regular_file(full, ec)) throw ApiError(400, "'" + relative + "' is not a file");
  try {
    return read_text_file(full.string());
  } catch (const InputError& e) {
    throw ApiError(500, "'" + relative + "': " + e.diagnostic().message);
  }
}

std::size_t TaskFolder::write(const std::string& relative, const std::string& text, bool create) {
  fs::path full = resolve(relative);
  std::lock_guard lock(write_mutex_);
  std::error_code ec;
  if (fs::exists(full, ec)) {
    if (create) throw ApiError(409, "'" + relative + "' exists already");
    if (!fs::is_regular_file(full, ec)) throw ApiError(400, "'" + relative + "' is not a file");
  } else {
    fs::create_directories(full.parent_path(), ec);
    if (ec) throw ApiError(500, "cannot create the folder of '" + relative + "': " + ec.message());
  }
  try {
    write_text_file(full.string(), text);
  } catch (const InputError& e) {
    throw ApiError(500, "'" + relative + "': " + e.diagnostic().message);
  }
  return text.size();
}

}  // namespace mnemo::studio
