#include "synth/portfolio.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>

#include "synth/result_codec.hpp"

namespace mnemo {

namespace {

using Clock = std::chrono::steady_clock;

// A child's answer on its pipe: 'R' and an encoded result, 'T' and the three sizes of a
// ControllerTooLarge (an answer too: every configuration would give it), or 'E' and the message of
// what else it threw.
void write_fully(int fd, const std::string& data) {
  std::size_t done = 0;
  while (done < data.size()) {
    ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // the parent is gone or no longer listening: nobody to tell
    done += static_cast<std::size_t>(n);
  }
}

[[noreturn]] void run_child(const Gr1Spec& spec, const SynthesisOptions& configuration, pid_t parent, int fd) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(1);  // the parent died before the line above took effect
  std::string answer;
  try {
    answer = "R" + encode_result(synthesize(spec, configuration));
  } catch (const ControllerTooLarge& e) {
    answer = "T" + std::to_string(e.bound) + " " + std::to_string(e.states) + " " + std::to_string(e.transitions);
  } catch (const std::exception& e) {
    answer = std::string("E") + e.what();
  } catch (...) {
    answer = "Ean unknown error";
  }
  write_fully(fd, answer);
  _exit(0);  // not exit(): the parent's atexit handlers and buffered output are the parent's
}

struct Run {
  pid_t pid = -1;
  int fd = -1;  // read end of the child's pipe; -1 once it reached end of file
  std::string bytes;
  bool reaped = false;
  rusage usage{};
};

// Owns the children: whatever way synthesize_portfolio leaves, none is left running or unreaped.
class Runs {
 public:
  ~Runs() {
    for (Run& r : runs_) finish(r, true);
  }

  void start(const Gr1Spec& spec, const SynthesisOptions& configuration) {
    int ends[2];
    if (pipe(ends) != 0) throw std::system_error(errno, std::generic_category(), "portfolio: pipe");
    pid_t parent = getpid();
    pid_t pid = fork();
    if (pid < 0) {
      int error = errno;
      close(ends[0]);
      close(ends[1]);
      throw std::system_error(error, std::generic_category(), "portfolio: fork");
    }
    if (pid == 0) {
      close(ends[0]);
      for (const Run& r : runs_)
        if (r.fd >= 0) close(r.fd);
      run_child(spec, configuration, parent, ends[1]);
    }
    close(ends[1]);
    runs_.push_back(Run{pid, ends[0], {}, false, {}});
  }

  // Kills a run that has not answered (when `kill_it`), closes its pipe and reaps it.
  static void finish(Run& r, bool kill_it) {
    if (r.reaped) return;
    if (kill_it) ::kill(r.pid, SIGKILL);
    if (r.fd >= 0) close(r.fd);
    r.fd = -1;
    int status = 0;
    while (wait4(r.pid, &status, 0, &r.usage) < 0 && errno == EINTR) {
    }
    r.reaped = true;
  }

  std::vector<Run>& all() { return runs_; }

 private:
  std::vector<Run> runs_;
};

std::string failure_of(const Run& r) {
  if (!r.bytes.empty() && r.bytes[0] == 'E') return r.bytes.substr(1);
  return "a synthesis process ended without an answer (out of memory, or killed)";
}

double seconds_of(const timeval& t) { return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) * 1e-6; }

}  // namespace

std::vector<SynthesisOptions> portfolio_configurations(const SynthesisOptions& base, int jobs) {
  std::vector<SynthesisOptions> configurations{base};
  auto add = [&](const SynthesisOptions& other) {
    if (static_cast<int>(configurations.size()) < jobs) configurations.push_back(other);
  };
  auto with_budget = [&](int budget) {
    SynthesisOptions other = base;
    other.cluster_nodes = budget;
    if (budget != base.cluster_nodes) add(other);
  };
  // In order of what they added to the base (budget 2000, declaration order) on the specs slugs
  // left undecided (synthesis.hpp): the budget 1000 decides moving_obstacle_64x64_28 and speeds up
  // factory 7x5_2_10; the other starting order (variable_order.hpp) decides cinderella n7c1_33,
  // which no budget does; 500 takes amba_09 faster. Raced as the second of two processes on 2
  // cores the other order lost more (factory 7x5_2_10, moving_obstacle_64x64_27: the two share
  // the memory bandwidth, each about 1.3x slower) than it won.
  with_budget(1000);
  SynthesisOptions reordered = base;
  reordered.force_order = !base.force_order;
  add(reordered);
  with_budget(500);
  with_budget(0);
  return configurations;
}

SynthesisResult synthesize_portfolio(const Gr1Spec& spec, const PortfolioOptions& options) {
  const std::vector<SynthesisOptions>& configurations = options.configurations;
  if (configurations.empty()) throw std::invalid_argument("synthesize_portfolio: no configuration");
  if (configurations.size() == 1) return synthesize(spec, configurations.front());

  Runs runs;
  std::optional<std::size_t> winner;
  auto last_start = Clock::now();
  runs.start(spec, configurations[0]);
  while (!winner) {
    std::vector<pollfd> watched;
    std::vector<std::size_t> index;
    for (std::size_t i = 0; i < runs.all().size(); ++i)
      if (runs.all()[i].fd >= 0) {
        watched.push_back({runs.all()[i].fd, POLLIN, 0});
        index.push_back(i);
      }
    bool more = runs.all().size() < configurations.size();
    if (watched.empty() && !more) break;  // every run failed
    int timeout_ms = -1;
    if (more) {
      auto due = last_start + std::chrono::duration<double>(options.stagger_seconds);
      auto left = std::chrono::duration_cast<std::chrono::milliseconds>(due - Clock::now()).count();
      timeout_ms = watched.empty() ? 0 : static_cast<int>(std::max<long long>(0, left));
    }
    int ready = poll(watched.data(), watched.size(), timeout_ms);
    if (ready < 0) {
      if (errno == EINTR) continue;
      throw std::system_error(errno, std::generic_category(), "portfolio: poll");
    }
    if (ready == 0) {
      last_start = Clock::now();
      runs.start(spec, configurations[runs.all().size()]);
      continue;
    }
    for (std::size_t w = 0; w < watched.size() && !winner; ++w) {
      if (!(watched[w].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      Run& run = runs.all()[index[w]];
      char chunk[1 << 16];
      ssize_t n = read(run.fd, chunk, sizeof chunk);
      if (n < 0 && errno == EINTR) continue;
      if (n > 0) {
        run.bytes.append(chunk, static_cast<std::size_t>(n));
        continue;
      }
      Runs::finish(run, false);  // end of file: the child has written all it will
      if (!run.bytes.empty() && (run.bytes[0] == 'R' || run.bytes[0] == 'T')) winner = index[w];
    }
  }

  double cpu = 0, peak_mib = 0;
  for (Run& r : runs.all()) {
    Runs::finish(r, true);
    cpu += seconds_of(r.usage.ru_utime) + seconds_of(r.usage.ru_stime);
    peak_mib += static_cast<double>(r.usage.ru_maxrss) / 1024.0;  // Linux: KiB
  }
  if (!winner) throw std::runtime_error(failure_of(runs.all().front()));

  const std::string& answer = runs.all()[*winner].bytes;
  if (answer[0] == 'T') {
    std::size_t bound = 0, states = 0, transitions = 0;
    std::istringstream(answer.substr(1)) >> bound >> states >> transitions;
    throw ControllerTooLarge(bound, states, transitions);
  }
  SynthesisResult result = decode_result(std::string_view(answer).substr(1));
  result.stats.push_back({"portfolio.winner", static_cast<double>(*winner)});
  result.stats.push_back({"portfolio.processes", static_cast<double>(runs.all().size())});
  result.stats.push_back({"portfolio.cpu_seconds", cpu});
  result.stats.push_back({"portfolio.peak_mib_sum", peak_mib});
  return result;
}

}  // namespace mnemo
