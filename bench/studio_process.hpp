// `mnemo studio FOLDER` as a child process for the studio's benches: started on a port the system
// chooses, its printed address read back (port and secret), the share of the CPU it used
// (utime + stime from /proc/PID/stat), and stopped with SIGTERM when done.
#pragma once

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace mnemo::bench {

class StudioProcess {
 public:
  StudioProcess(const std::string& binary, const std::string& folder) {
    int out[2];
    if (pipe(out) != 0) throw std::runtime_error("no pipe");
    pid_ = fork();
    if (pid_ == 0) {
      dup2(out[1], 1);
      execl(binary.c_str(), binary.c_str(), "studio", folder.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    close(out[1]);
    std::string line;
    for (char c; read(out[0], &c, 1) == 1 && c != '\n';) line += c;
    close(out[0]);
    if (line.find("?token=") == std::string::npos) throw std::runtime_error("mnemo studio printed no address: " + line);
    port_ = static_cast<unsigned short>(std::stoi(line.substr(line.rfind(':') + 1)));
    token_ = line.substr(line.find("?token=") + 7);
  }
  ~StudioProcess() {
    kill(pid_, SIGTERM);
    int status = 0;
    waitpid(pid_, &status, 0);
  }
  StudioProcess(const StudioProcess&) = delete;
  StudioProcess& operator=(const StudioProcess&) = delete;

  pid_t pid() const { return pid_; }
  unsigned short port() const { return port_; }
  const std::string& token() const { return token_; }
  std::string host() const { return "127.0.0.1:" + std::to_string(port_); }

  // CPU seconds the studio has used so far.
  double cpu_seconds() const {
    std::ifstream in("/proc/" + std::to_string(pid_) + "/stat");
    std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::istringstream fields(stat.substr(stat.rfind(')') + 2));
    std::string field;
    double utime = 0, stime = 0;
    for (int i = 3; i <= 15 && fields >> field; ++i) {
      if (i == 14) utime = std::stod(field);
      if (i == 15) stime = std::stod(field);
    }
    return (utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
  }

 private:
  pid_t pid_ = -1;
  unsigned short port_ = 0;
  std::string token_;
};

}  // namespace mnemo::bench
