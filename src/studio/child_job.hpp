// One piece of work run in a child process (fork), bounded in time and memory, cancellable.
//
// BuDDy keeps one node table in globals and is not thread-safe, so the studio never synthesizes in
// its own process: each synthesis (and explanation) forks, works, and sends its answer back through
// a pipe, as synth/portfolio.hpp runs its configurations. The child dies with the server
// (PR_SET_PDEATHSIG), has RLIMIT_AS (not under AddressSanitizer, whose shadow memory needs the
// address space), closes the server's descriptors, and is killed at its deadline or on cancel(). A
// watcher thread reads the pipe and reaps the child; the pid is never signalled once reaped (waitid
// with WNOWAIT first), so a cancel cannot hit a recycled pid.
#pragma once

#include <sys/types.h>

#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace mnemo::studio {

struct ChildLimits {
  double seconds = 120;
  std::size_t memory_bytes = std::size_t{8} << 30;
};

class ChildJob {
 public:
  enum class State { Running, Done, Failed, Cancelled };

  // Forks and runs `work` in the child; its returned bytes are the answer. An exception in the
  // child, a crash, the memory limit or the deadline make the job Failed with a message.
  ChildJob(std::function<std::string()> work, ChildLimits limits);
  ~ChildJob();  // kills a child still running and joins the watcher
  ChildJob(const ChildJob&) = delete;
  ChildJob& operator=(const ChildJob&) = delete;

  void cancel();
  State state() const;
  // Blocks until the job has ended (or `seconds` passed); returns whether it has.
  bool wait(double seconds) const;
  const std::string& answer() const;   // valid once Done
  std::string failure() const;         // why it Failed

 private:
  void watch(int fd, double seconds);
  void kill_locked();

  pid_t pid_ = -1;
  mutable std::mutex mutex_;
  mutable std::condition_variable ended_;
  State state_ = State::Running;
  bool reaped_ = false;
  std::string answer_, failure_;
  std::thread watcher_;
};

const char* state_name(ChildJob::State s);  // "running", "done", "failed", "cancelled"

}  // namespace mnemo::studio
