#include "studio/child_job.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>

#include "studio/child_process.hpp"

namespace mnemo::studio {

const char* state_name(ChildJob::State s) {
  switch (s) {
    case ChildJob::State::Running: return "running";
    case ChildJob::State::Done: return "done";
    case ChildJob::State::Failed: return "failed";
    case ChildJob::State::Cancelled: return "cancelled";
  }
  return "failed";
}

ChildJob::ChildJob(const std::string& kind, const std::string& input, ChildLimits limits) {
  SpawnedChild child = spawn_child(kind, limits.memory_bytes);
  pid_ = child.pid;
  // A child that is gone already is seen by the watcher: no answer.
  send_fully(child.socket, frame(input));
  watcher_ = std::thread([this, fd = child.socket, seconds = limits.seconds] { watch(fd, seconds); });
}

ChildJob::~ChildJob() {
  cancel();
  if (watcher_.joinable()) watcher_.join();
}

void ChildJob::kill_locked() {
  if (!reaped_ && pid_ > 0) ::kill(pid_, SIGKILL);
}

void ChildJob::cancel() {
  std::lock_guard lock(mutex_);
  if (state_ != State::Running) return;
  state_ = State::Cancelled;
  kill_locked();
}

void ChildJob::watch(int fd, double seconds) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
  std::string bytes;
  bool timed_out = false;
  for (;;) {
    auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) {
      timed_out = true;
      break;
    }
    pollfd p{fd, POLLIN, 0};
    int ready = poll(&p, 1, static_cast<int>(std::min<long long>(left, 1000)));
    if (ready < 0 && errno != EINTR) break;
    if (ready <= 0) continue;
    char chunk[1 << 16];
    ssize_t n = read(fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // end of file: the child said all it will (or died)
    bytes.append(chunk, static_cast<std::size_t>(n));
  }
  close(fd);
  if (timed_out) {
    std::lock_guard lock(mutex_);
    kill_locked();
  }
  // Wait for the end without reaping, so that cancel() never signals a pid the system reused.
  siginfo_t info{};
  while (waitid(P_PID, static_cast<id_t>(pid_), &info, WEXITED | WNOWAIT) < 0 && errno == EINTR) {
  }
  std::lock_guard lock(mutex_);
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  reaped_ = true;
  if (state_ == State::Running) {
    if (timed_out) {
      state_ = State::Failed;
      failure_ = "the synthesis took longer than " + std::to_string(static_cast<int>(seconds)) + " s and was stopped";
    } else if (!bytes.empty() && bytes[0] == 'R') {
      state_ = State::Done;
      answer_ = bytes.substr(1);
    } else {
      state_ = State::Failed;
      failure_ = !bytes.empty() && bytes[0] == 'E'
                     ? bytes.substr(1)
                     : "the synthesis process ended without an answer (out of memory, or killed)";
    }
  }
  ended_.notify_all();
}

ChildJob::State ChildJob::state() const {
  std::lock_guard lock(mutex_);
  return state_;
}

bool ChildJob::wait(double seconds) const {
  std::unique_lock lock(mutex_);
  return ended_.wait_for(lock, std::chrono::duration<double>(seconds), [&] { return reaped_; });
}

const std::string& ChildJob::answer() const { return answer_; }

std::string ChildJob::failure() const {
  std::lock_guard lock(mutex_);
  return failure_;
}

bool ChildSlot::hold(std::shared_ptr<ChildJob> job) {
  std::lock_guard lock(mutex_);
  if (cancelled_) {
    job->cancel();
    return false;
  }
  job_ = std::move(job);
  return true;
}

void ChildSlot::release() {
  std::lock_guard lock(mutex_);
  job_.reset();
}

void ChildSlot::cancel() {
  std::lock_guard lock(mutex_);
  cancelled_ = true;
  if (job_) job_->cancel();
}

}  // namespace mnemo::studio
