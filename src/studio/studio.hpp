// The studio's HTTP API (docs/studio-api.md) as a function from a request to an answer, apart from
// the network (studio/server.hpp carries requests here): files of the folder, compile, regions,
// synthesis jobs, live runs and their downloads, and the page's static files.
//
// Every failure is an answer, never an exception: ApiError with its status, InputError as 400 with
// its located diagnostic, anything else 500 with a message.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "studio/job_table.hpp"
#include "studio/run_table.hpp"
#include "studio/task_folder.hpp"

namespace mnemo::studio {

struct HttpCall {
  std::string method;  // "GET", "PUT", ...
  std::string target;  // path and query, as sent: "/api/file?path=a%2Fb.spec"
  std::string body;
};

struct HttpAnswer {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
  std::string filename;  // for downloads: Content-Disposition
};

struct StudioOptions {
  std::filesystem::path folder;
  std::filesystem::path web_dir;  // the built page; missing: `/` says so
  ChildLimits limits;
};

class Studio {
 public:
  explicit Studio(const StudioOptions& options);
  ~Studio();

  HttpAnswer handle(const HttpCall& call);
  RunTable& runs() { return runs_; }
  // Cancels every job and ends every run (their children killed, their threads joined).
  void shutdown();

 private:
  HttpAnswer route(const std::string& method, const std::string& path, const std::map<std::string, std::string>& query,
                   const std::string& body);
  HttpAnswer static_file(const std::string& path) const;

  TaskFolder folder_;
  std::filesystem::path web_dir_;
  JobTable jobs_;
  RunTable runs_;
};

// "%2F" and "+" decoded; throws ApiError 400 for a malformed escape.
std::string url_decode(const std::string& text);

}  // namespace mnemo::studio
