// Runs the built `mnemo` as a child process for the tests, with its output in files, stoppable by a
// signal, and always ended: a child still running at the deadline is killed.
#pragma once

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace mnemo::test {

struct Child {
  pid_t pid = -1;
  std::string out_file, err_file;
  int code = -1;

  static Child start(const std::vector<std::string>& args, const std::string& dir) {
    Child c;
    c.out_file = dir + "/stdout.txt";
    c.err_file = dir + "/stderr.txt";
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    c.pid = fork();
    if (c.pid == 0) {
      if (!freopen(c.out_file.c_str(), "w", stdout) || !freopen(c.err_file.c_str(), "w", stderr)) _exit(127);
      execv(argv[0], argv.data());
      _exit(127);
    }
    return c;
  }
  // The exit code (128 + signal when killed); kills the child after `seconds`.
  int wait(double seconds) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(static_cast<long long>(seconds * 1000));
    int status = 0;
    while (waitpid(pid, &status, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() > until) {
        kill(pid, SIGKILL);
        waitpid(pid, &status, 0);
        return code = 999;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  std::string out() const { return slurp(out_file); }
  std::string err() const { return slurp(err_file); }
  static std::string slurp(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
};

}  // namespace mnemo::test
