// The folder the studio serves (FOLDER of `mnemo studio`): every file the API reads or writes is
// named by a `/`-separated path relative to it and must stay inside it.
//
// A path is refused (ApiError 403) when it is absolute, has a `..` component, or leads out of the
// folder once symbolic links are followed (canonical paths compared component by component); an
// empty or NUL-carrying path is malformed (400). Writes are atomic (io/text_file.hpp) and serialized,
// so two tabs saving the same file leave one of the two texts whole, never a mix.
#pragma once

#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

namespace mnemo::studio {

// Whether `p` is `root` or below it, both canonical (symbolic links resolved): the one test every
// file the studio serves or writes passes.
bool path_inside(const std::filesystem::path& root, const std::filesystem::path& p);

struct FolderListing {
  std::string root;  // the folder's own name
  std::vector<std::string> specs, regions, scenarios;  // relative paths, sorted
  std::vector<std::string> robots;  // the .json files that are ROBOT.json files (a "transport" key), not in scenarios
};

class TaskFolder {
 public:
  // Throws std::runtime_error when `root` is not a folder.
  explicit TaskFolder(const std::filesystem::path& root);

  const std::filesystem::path& root() const { return root_; }
  // The file `relative` names, checked as above; `what` names the request field in messages.
  std::filesystem::path resolve(const std::string& relative, const std::string& what = "path") const;

  FolderListing list() const;
  std::string read(const std::string& relative) const;  // 404 when missing, 400 for a folder
  // Writes atomically; with `create`, 409 when the file exists. Returns the bytes written.
  std::size_t write(const std::string& relative, const std::string& text, bool create);

 private:
  std::filesystem::path root_;  // canonical
  std::mutex write_mutex_;
};

}  // namespace mnemo::studio
