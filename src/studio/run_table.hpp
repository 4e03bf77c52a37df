// The studio's live runs (POST /api/runs, the WebSocket /api/runs/ID/live, downloads, DELETE):
// r1, r2, ... POST compiles the task (a located 400 at once) and answers with a LiveRun
// (studio/live_run.hpp) still "synthesizing": its own thread waits for the synthesis child
// (studio/child_job.hpp, the controller passed back over the pipe) and starts the run, so no
// server thread waits for a child.
#pragma once

#include <nlohmann/json.hpp>

#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "studio/child_job.hpp"
#include "studio/live_run.hpp"
#include "studio/task_folder.hpp"

namespace mnemo::studio {

class RunTable {
 public:
  static constexpr std::size_t kMaxRuns = 16;  // each holds a thread and its trace

  RunTable(TaskFolder& folder, ChildLimits limits) : folder_(folder), limits_(limits) {}
  // The body of POST /api/runs; answers LiveRun::describe(), {"run", "state": "synthesizing", ...}.
  nlohmann::json create(const nlohmann::json& body);
  std::shared_ptr<LiveRun> find(const std::string& id) const;  // ApiError 404
  nlohmann::json status(const std::string& id) const;
  nlohmann::json remove(const std::string& id);
  Download download(const std::string& id, const std::string& file) const;
  void end_all(const std::string& reason);

 private:
  TaskFolder& folder_;
  ChildLimits limits_;
  mutable std::mutex mutex_;
  std::map<std::string, std::shared_ptr<LiveRun>> runs_;
  long next_ = 1;
};

}  // namespace mnemo::studio
