// `mnemo studio` as a user starts it: one line with the address and its secret (new at each start),
// served until SIGTERM, then a clean exit 0; a warning when it listens beyond 127.0.0.1; --no-token
// only on loopback; bad usage is exit 2.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "studio_client.hpp"

namespace mnemo::testing {
namespace {

struct Child {
  pid_t pid = -1;
  int out = -1, err = -1;
};

Child start_studio(const std::vector<std::string>& args) {
  int out[2], err[2];
  EXPECT_EQ(pipe(out), 0);
  EXPECT_EQ(pipe(err), 0);
  Child c;
  c.pid = fork();
  if (c.pid == 0) {
    dup2(out[1], 1);
    dup2(err[1], 2);
    close(out[0]);
    close(err[0]);
    std::vector<char*> argv{const_cast<char*>(MNEMO_BINARY), const_cast<char*>("studio")};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(MNEMO_BINARY, argv.data());
    _exit(127);
  }
  close(out[1]);
  close(err[1]);
  c.out = out[0];
  c.err = err[0];
  return c;
}

// Everything the fd gives within `seconds`, up to its end of file or the first newline when asked.
std::string read_for(int fd, double seconds, bool line_only) {
  std::string text;
  auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, 100) <= 0) continue;
    char c;
    if (read(fd, &c, 1) != 1) break;
    text += c;
    if (line_only && c == '\n') break;
  }
  return text;
}

// Waits at most `seconds` for the child; kills it past that. Its exit code, or -1.
int finish(pid_t pid, double seconds) {
  auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  int status = 0;
  while (std::chrono::steady_clock::now() < end) {
    if (waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return -1;
}

// GET /api/files with this Authorization ("" : none); the status and body.
std::pair<int, std::string> files(int port, const std::string& authorization) {
  net::io_context io;
  tcp::socket socket(io);
  socket.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)));
  set_timeouts(socket, 30);
  http::request<http::string_body> request(http::verb::get, "/api/files", 11);
  request.set(http::field::host, "127.0.0.1:" + std::to_string(port));
  if (!authorization.empty()) request.set(http::field::authorization, authorization);
  http::write(socket, request);
  beast::flat_buffer buffer;
  http::response<http::string_body> response;
  http::read(socket, buffer, response);
  return {static_cast<int>(response.result_int()), response.body()};
}

TEST(StudioCommand, PrintsOneLineWithItsSecretServesAndEndsCleanlyOnSigterm) {
  TempFolder t;
  Child c = start_studio({t.tasks().string(), "--port", "0"});
  std::string line = read_for(c.out, 30, true);
  ASSERT_EQ(line.rfind("studio: http://127.0.0.1:", 0), 0u) << line;
  ASSERT_EQ(line.back(), '\n');
  int port = std::stoi(line.substr(25));
  ASSERT_GT(port, 0);
  const std::size_t at = line.find("/?token=");
  ASSERT_NE(at, std::string::npos) << line;
  const std::string token = line.substr(at + 8, line.size() - at - 9);
  EXPECT_EQ(token.size(), 48u);
  EXPECT_EQ(token.find_first_not_of("0123456789abcdef"), std::string::npos) << token;
  EXPECT_EQ(files(port, "").first, 403);
  auto [status, body] = files(port, "token " + token);
  EXPECT_EQ(status, 200);
  EXPECT_NE(body.find("restaurant/restaurant.spec"), std::string::npos);
  ASSERT_EQ(kill(c.pid, SIGTERM), 0);
  EXPECT_EQ(finish(c.pid, 30), 0);
  EXPECT_EQ(read_for(c.out, 1, false), "");  // exactly one line
  EXPECT_EQ(read_for(c.err, 1, false), "");
  close(c.out);
  close(c.err);

  // A new start, a new secret.
  Child again = start_studio({t.tasks().string(), "--port", "0"});
  std::string second = read_for(again.out, 30, true);
  EXPECT_NE(second.find("/?token="), std::string::npos) << second;
  EXPECT_EQ(second.find(token), std::string::npos);
  kill(again.pid, SIGTERM);
  EXPECT_EQ(finish(again.pid, 30), 0);
  close(again.out);
  close(again.err);
}

TEST(StudioCommand, NoTokenServesScriptsOnLoopbackOnlyAndIsRefusedBeyond) {
  TempFolder t;
  Child c = start_studio({t.tasks().string(), "--no-token"});
  std::string line = read_for(c.out, 30, true);
  ASSERT_EQ(line.rfind("studio: http://127.0.0.1:", 0), 0u) << line;
  EXPECT_EQ(line.find("token"), std::string::npos) << line;
  EXPECT_EQ(files(std::stoi(line.substr(25)), "").first, 200);
  kill(c.pid, SIGTERM);
  EXPECT_EQ(finish(c.pid, 30), 0);
  close(c.out);
  close(c.err);

  Child open = start_studio({t.tasks().string(), "--no-token", "--host", "0.0.0.0"});
  EXPECT_EQ(finish(open.pid, 30), 2);
  EXPECT_NE(read_for(open.err, 2, false).find("--no-token cannot go with --host 0.0.0.0"), std::string::npos);
  EXPECT_EQ(read_for(open.out, 1, false), "");
  close(open.out);
  close(open.err);
}

TEST(StudioCommand, WarnsWhenNotOnlyOn127001AndRefusesAMissingFolder) {
  TempFolder t;
  Child c = start_studio({t.tasks().string(), "--host", "127.0.0.2"});
  std::string line = read_for(c.out, 30, true);
  EXPECT_EQ(line.rfind("studio: http://127.0.0.2:", 0), 0u) << line;
  std::string warning = read_for(c.err, 2, true);
  EXPECT_NE(warning.find("warning: the studio listens on 127.0.0.2"), std::string::npos) << warning;
  kill(c.pid, SIGINT);
  EXPECT_EQ(finish(c.pid, 30), 0);
  close(c.out);
  close(c.err);

  Child bad = start_studio({(t.tasks() / "none").string()});
  EXPECT_EQ(finish(bad.pid, 30), 2);
  EXPECT_NE(read_for(bad.err, 2, false).find("is not a folder"), std::string::npos);
  close(bad.out);
  close(bad.err);
}

}  // namespace
}  // namespace mnemo::testing
