// The one way the tests run a program as a child process (the built `mnemo`, usually): fork and exec
// without a shell unless asked, its standard output and error into files (read once it has ended) or
// into pipes (read while it runs, as `mnemo studio`'s printed URL), and always ended: a child still
// running at the deadline is killed, so a hung command fails its test instead of hanging CTest.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace mnemo::test_support {

class Child {
 public:
  pid_t pid = -1;
  int code = -1;
  int out_fd = -1, err_fd = -1;  // with start_piped: the ends the test reads
  std::string out_file, err_file;

  // `args[0]` is the program's path; its output goes into `out_file` and `err_file`.
  static Child start(const std::vector<std::string>& args, const std::string& out_path, const std::string& err_path) {
    Child c;
    c.out_file = out_path;
    c.err_file = err_path;
    c.spawn(args, [&] {
      return std::freopen(c.out_file.c_str(), "w", stdout) != nullptr && std::freopen(c.err_file.c_str(), "w", stderr) != nullptr;
    });
    return c;
  }
  // The same with the output in DIR/stdout.txt and DIR/stderr.txt.
  static Child start(const std::vector<std::string>& args, const std::string& dir) {
    return start(args, dir + "/stdout.txt", dir + "/stderr.txt");
  }
  // `command` run by /bin/sh in `dir` (the tests quote what needs quoting), output into files.
  static Child shell(const std::string& command, const std::string& dir, const std::string& out_path, const std::string& err_path) {
    std::string line = "cd '";  // appended piece by piece: GCC 12 misreads "'" + s as overlapping copies
    line += dir;
    line += "' && ";
    line += command;
    return start({"/bin/sh", "-c", line}, out_path, err_path);
  }
  // Output into pipes, read with read() while the child runs.
  static Child start_piped(const std::vector<std::string>& args) {
    int out[2], err[2];
    Child c;
    if (pipe(out) != 0) return c;
    if (pipe(err) != 0) {
      close(out[0]);
      close(out[1]);
      return c;
    }
    c.spawn(args, [&] {
      dup2(out[1], 1);
      dup2(err[1], 2);
      close(out[0]);
      close(err[0]);
      return true;
    });
    close(out[1]);
    close(err[1]);
    c.out_fd = out[0];
    c.err_fd = err[0];
    return c;
  }

  // The exit code (128 + the signal when killed by one); 999 when it was still running after
  // `seconds` and was killed then.
  int wait(double seconds) {
    if (pid <= 0) return code = 127;
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(static_cast<long long>(seconds * 1000));
    int status = 0;
    while (waitpid(pid, &status, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() > until) {
        kill(pid, SIGKILL);
        waitpid(pid, &status, 0);
        pid = -1;
        return code = 999;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    pid = -1;
    return code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  void signal(int sig) const {
    if (pid > 0) kill(pid, sig);
  }

  // With start(): what it wrote.
  std::string out() const { return slurp(out_file); }
  std::string err() const { return slurp(err_file); }
  // With start_piped(): what `fd` gives within `seconds`, up to its end or, when `line_only`, the
  // first newline.
  static std::string read(int fd, double seconds, bool line_only) {
    std::string text;
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
      pollfd p{fd, POLLIN, 0};
      if (poll(&p, 1, 100) <= 0) continue;
      char c;
      if (::read(fd, &c, 1) != 1) break;
      text += c;
      if (line_only && c == '\n') break;
    }
    return text;
  }

  static std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

 private:
  template <class Redirect>
  void spawn(const std::vector<std::string>& args, Redirect redirect) {
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    pid = fork();
    if (pid == 0) {
      if (!redirect()) _exit(127);
      execv(argv[0], argv.data());
      _exit(127);
    }
  }
};

}  // namespace mnemo::test_support
