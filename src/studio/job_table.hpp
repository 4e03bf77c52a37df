// The studio's synthesis jobs (POST /api/synthesize, GET and DELETE /api/jobs/ID): each a child
// process (studio/child_job.hpp), named j1, j2, ... Finished jobs are kept for GET until there are
// more than kKept of them; the oldest finished are dropped first.
#pragma once

#include <nlohmann/json.hpp>

#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "studio/child_job.hpp"
#include "studio/compile_view.hpp"
#include "studio/task_folder.hpp"

namespace mnemo::studio {

class JobTable {
 public:
  static constexpr std::size_t kKept = 64;

  explicit JobTable(ChildLimits limits) : limits_(limits) {}
  // The request must compile (the child compiles it again from the same texts and files); an
  // unrealizable answer lists the repairs of its text as edited.
  std::string start(const TaskFolder& folder, const TaskRequest& request);
  // {"job", "state", "result"?, "error"?}; ApiError 404 for an unknown id.
  nlohmann::json status(const std::string& id) const;
  nlohmann::json cancel(const std::string& id);
  void cancel_all();

 private:
  std::shared_ptr<ChildJob> find(const std::string& id) const;

  ChildLimits limits_;
  mutable std::mutex mutex_;
  std::map<long, std::shared_ptr<ChildJob>> jobs_;
  long next_ = 1;
};

}  // namespace mnemo::studio
