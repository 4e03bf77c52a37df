#include "studio/child_process.hpp"

#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <mutex>
#include <system_error>
#include <vector>

extern char** environ;

namespace mnemo::studio {

namespace {

std::mutex binary_mutex;
std::string& binary() {
  static std::string path = "/proc/self/exe";
  return path;
}

// posix_spawn's own cleanup, whichever way the spawn goes.
struct SpawnSetup {
  posix_spawn_file_actions_t actions;
  posix_spawnattr_t attributes;
  SpawnSetup() {
    posix_spawn_file_actions_init(&actions);
    posix_spawnattr_init(&attributes);
  }
  ~SpawnSetup() {
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attributes);
  }
};

}  // namespace

void set_child_binary(std::string path) {
  std::lock_guard lock(binary_mutex);
  binary() = std::move(path);
}

std::string child_binary() {
  std::lock_guard lock(binary_mutex);
  return binary();
}

std::string frame(const std::string& bytes) { return std::to_string(bytes.size()) + "\n" + bytes; }

bool send_fully(int fd, const std::string& data) {
  std::size_t done = 0;
  while (done < data.size()) {
    ssize_t n = ::send(fd, data.data() + done, data.size() - done, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

SpawnedChild spawn_child(const std::string& kind, std::size_t memory_bytes) {
  int ends[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, ends) != 0)
    throw std::system_error(errno, std::generic_category(), "studio: socketpair");
  SpawnSetup setup;
  posix_spawn_file_actions_adddup2(&setup.actions, ends[1], 0);  // dup2 clears close-on-exec
  posix_spawn_file_actions_adddup2(&setup.actions, ends[1], 1);
  posix_spawn_file_actions_addclosefrom_np(&setup.actions, 3);  // stderr stays: the child's crash reports
  // The server ignores SIGPIPE and may block signals on its threads; the child starts clean.
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);
  posix_spawnattr_setsigmask(&setup.attributes, &none);
  posix_spawnattr_setsigdefault(&setup.attributes, &defaults);
  posix_spawnattr_setflags(&setup.attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  const std::string program = child_binary();
  std::vector<std::string> args = {program, "studio-child", kind, "--parent", std::to_string(::getpid()),
                                   "--memory", std::to_string(memory_bytes)};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int error = posix_spawn(&pid, program.c_str(), &setup.actions, &setup.attributes, argv.data(), environ);
  ::close(ends[1]);
  if (error != 0) {
    ::close(ends[0]);
    throw std::system_error(error, std::generic_category(), "studio: cannot start " + program);
  }
  return {pid, ends[0]};
}

}  // namespace mnemo::studio
