// The studio's live runs (POST /api/runs, the WebSocket /api/runs/ID/live, downloads, DELETE):
// r1, r2, ... A run is created by compiling the task, synthesizing its controller in a child
// process (studio/child_job.hpp, the explicit controller passed back over the pipe) and starting a
// LiveRun (studio/live_run.hpp) on it.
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
  // The body of POST /api/runs; answers {"run", "columns", "sensors", "actions", "memory"}.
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
