// One piece of work run in a child process, bounded in time and memory, cancellable.
//
// BuDDy keeps one node table in globals and is not thread-safe, so the studio never synthesizes in
// its own process: each synthesis (and explanation) is a child, `mnemo studio-child KIND`
// (studio/child_process.hpp: spawned, never forked from the threaded server; studio/child_main.hpp
// says what each KIND does with its input), that sends its answer back over its socket. The child
// ends with the server, has RLIMIT_AS (not under AddressSanitizer, whose shadow memory needs the
// address space), holds none of the server's descriptors, and is killed at its deadline or on
// cancel(). A watcher thread reads the answer and reaps the child; the pid is never signalled once
// reaped (waitid with WNOWAIT first), so a cancel cannot hit a recycled pid.
#pragma once

#include <sys/types.h>

#include <condition_variable>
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

  // Starts the child of `kind` on `input`; its answer's bytes are answer(). An error in the child,
  // a crash, the memory limit or the deadline make the job Failed with a message. Throws
  // std::system_error when no child can be started.
  ChildJob(const std::string& kind, const std::string& input, ChildLimits limits);
  ~ChildJob();  // kills a child still running and joins the watcher
  ChildJob(const ChildJob&) = delete;
  ChildJob& operator=(const ChildJob&) = delete;

  void cancel();
  State state() const;
  // Blocks until the job has ended (or `seconds` passed); returns whether it has.
  bool wait(double seconds) const;
  const std::string& answer() const;   // valid once Done
  std::string failure() const;         // why it Failed
  pid_t pid() const { return pid_; }   // for the tests that kill it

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

const char* state_name(ChildJob::State s);

// The child a thread is waiting for, killable from another thread: a live run deleted while it
// synthesizes kills its child at once instead of waiting for it.
class ChildSlot {
 public:
  // Holds `job` until release(); returns false, the job killed, when cancel() came first.
  bool hold(std::shared_ptr<ChildJob> job);
  void release();
  // Kills the child held now and every one held from now on.
  void cancel();

 private:
  std::mutex mutex_;
  std::shared_ptr<ChildJob> job_;
  bool cancelled_ = false;
};  // "running", "done", "failed", "cancelled"

}  // namespace mnemo::studio
