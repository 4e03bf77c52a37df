#include "studio/child_job.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <stdexcept>
#include <system_error>

#include "studio/child_memory.hpp"

namespace mnemo::studio {

namespace {

void write_fully(int fd, const std::string& data) {
  std::size_t done = 0;
  while (done < data.size()) {
    ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // the server is gone or stopped listening
    done += static_cast<std::size_t>(n);
  }
}

[[noreturn]] void run_child(const std::function<std::string()>& work, const ChildLimits& limits, pid_t parent, int fd) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(1);
  // The server's sockets are not the child's business: holding them would keep the port bound and
  // connections open after the server closed them.
  if (fd > 3) close_range(3, static_cast<unsigned>(fd) - 1, 0);
  close_range(static_cast<unsigned>(fd) + 1, ~0U, 0);
  limit_child_memory(limits.memory_bytes);
  std::string answer;
  try {
    answer = "R" + work();
  } catch (const std::bad_alloc&) {
    answer = "Eout of memory (the limit is " + std::to_string(limits.memory_bytes >> 20) + " MiB)";
  } catch (const std::exception& e) {
    answer = std::string("E") + e.what();
  } catch (...) {
    answer = "Ean unknown error";
  }
  write_fully(fd, answer);
  _exit(0);  // not exit(): atexit handlers and buffers are the server's
}

}  // namespace

const char* state_name(ChildJob::State s) {
  switch (s) {
    case ChildJob::State::Running: return "running";
    case ChildJob::State::Done: return "done";
    case ChildJob::State::Failed: return "failed";
    case ChildJob::State::Cancelled: return "cancelled";
  }
  return "failed";
}

ChildJob::ChildJob(std::function<std::string()> work, ChildLimits limits) {
  int ends[2];
  if (pipe2(ends, O_CLOEXEC) != 0) throw std::system_error(errno, std::generic_category(), "studio: pipe");
  pid_t parent = getpid();
  pid_ = fork();
  if (pid_ < 0) {
    int error = errno;
    close(ends[0]);
    close(ends[1]);
    throw std::system_error(error, std::generic_category(), "studio: fork");
  }
  if (pid_ == 0) {
    close(ends[0]);
    run_child(work, limits, parent, ends[1]);
  }
  close(ends[1]);
  watcher_ = std::thread([this, fd = ends[0], seconds = limits.seconds] { watch(fd, seconds); });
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

}  // namespace mnemo::studio
