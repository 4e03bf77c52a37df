#include "studio/job_table.hpp"

#include "studio/api_error.hpp"
#include "studio/child_main.hpp"

namespace mnemo::studio {

namespace {

long job_number(const std::string& id) {
  if (id.size() < 2 || id[0] != 'j' || id.size() > 12) return -1;
  long n = 0;
  for (std::size_t i = 1; i < id.size(); ++i) {
    if (id[i] < '0' || id[i] > '9') return -1;
    n = n * 10 + (id[i] - '0');
  }
  return n;
}

}  // namespace

std::string JobTable::start(const TaskFolder& folder, const TaskRequest& request) {
  auto job = std::make_shared<ChildJob>("synthesize", synthesis_input(folder, request, false, false, kMaxLiveController, true), limits_);
  std::lock_guard lock(mutex_);
  long n = next_++;
  jobs_[n] = job;
  for (auto it = jobs_.begin(); jobs_.size() > kKept && it != jobs_.end();) {
    if (it->second->state() != ChildJob::State::Running) it = jobs_.erase(it);
    else ++it;
  }
  return std::string("j").append(std::to_string(n));  // not "j" + ...: GCC 12 warns falsely (-Wrestrict)
}

std::shared_ptr<ChildJob> JobTable::find(const std::string& id) const {
  std::lock_guard lock(mutex_);
  auto it = jobs_.find(job_number(id));
  if (it == jobs_.end()) throw ApiError(404, "no job '" + id + "'");
  return it->second;
}

nlohmann::json JobTable::status(const std::string& id) const {
  std::shared_ptr<ChildJob> job = find(id);
  ChildJob::State state = job->state();
  nlohmann::json out = {{"job", id}, {"state", state_name(state)}};
  if (state == ChildJob::State::Done) out["result"] = read_synthesis_answer(job->answer()).result;
  if (state == ChildJob::State::Failed) out["error"] = error_json(job->failure())["error"];
  return out;
}

nlohmann::json JobTable::cancel(const std::string& id) {
  std::shared_ptr<ChildJob> job = find(id);
  job->cancel();
  return {{"job", id}, {"state", state_name(job->state())}};
}

void JobTable::cancel_all() {
  std::lock_guard lock(mutex_);
  for (auto& [n, job] : jobs_) job->cancel();
}

}  // namespace mnemo::studio
