// `mnemo studio` as a user starts it: one line with the address and its secret (new at each start),
// served until SIGTERM, then a clean exit 0; a warning when it listens beyond 127.0.0.1; --no-token
// only on loopback; bad usage is exit 2.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "studio_client.hpp"
#include "support/child.hpp"

namespace mnemo::testing {
namespace {

using test_support::Child;

Child start_studio(const std::vector<std::string>& args) {
  std::vector<std::string> argv{MNEMO_BINARY, "studio"};
  argv.insert(argv.end(), args.begin(), args.end());
  return Child::start_piped(argv);
}

std::string read_for(int fd, double seconds, bool line_only) { return Child::read(fd, seconds, line_only); }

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
  std::string line = read_for(c.out_fd, 30, true);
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
  EXPECT_EQ(c.wait(30), 0);
  EXPECT_EQ(read_for(c.out_fd, 1, false), "");  // exactly one line
  EXPECT_EQ(read_for(c.err_fd, 1, false), "");
  close(c.out_fd);
  close(c.err_fd);

  // A new start, a new secret.
  Child again = start_studio({t.tasks().string(), "--port", "0"});
  std::string second = read_for(again.out_fd, 30, true);
  EXPECT_NE(second.find("/?token="), std::string::npos) << second;
  EXPECT_EQ(second.find(token), std::string::npos);
  kill(again.pid, SIGTERM);
  EXPECT_EQ(again.wait(30), 0);
  close(again.out_fd);
  close(again.err_fd);
}

TEST(StudioCommand, NoTokenServesScriptsOnLoopbackOnlyAndIsRefusedBeyond) {
  TempFolder t;
  Child c = start_studio({t.tasks().string(), "--no-token"});
  std::string line = read_for(c.out_fd, 30, true);
  ASSERT_EQ(line.rfind("studio: http://127.0.0.1:", 0), 0u) << line;
  EXPECT_EQ(line.find("token"), std::string::npos) << line;
  EXPECT_EQ(files(std::stoi(line.substr(25)), "").first, 200);
  kill(c.pid, SIGTERM);
  EXPECT_EQ(c.wait(30), 0);
  close(c.out_fd);
  close(c.err_fd);

  Child open = start_studio({t.tasks().string(), "--no-token", "--host", "0.0.0.0"});
  EXPECT_EQ(open.wait(30), 2);
  EXPECT_NE(read_for(open.err_fd, 2, false).find("--no-token cannot go with --host 0.0.0.0"), std::string::npos);
  EXPECT_EQ(read_for(open.out_fd, 1, false), "");
  close(open.out_fd);
  close(open.err_fd);
}

TEST(StudioCommand, WarnsWhenNotOnlyOnThisMachineAndRefusesAMissingFolder) {
  TempFolder t;
  // 127.0.0.2 is this machine too (all of 127.0.0.0/8 is loopback): no warning.
  Child c = start_studio({t.tasks().string(), "--host", "127.0.0.2"});
  std::string line = read_for(c.out_fd, 30, true);
  EXPECT_EQ(line.rfind("studio: http://127.0.0.2:", 0), 0u) << line;
  kill(c.pid, SIGINT);
  EXPECT_EQ(c.wait(30), 0);
  EXPECT_EQ(read_for(c.err_fd, 2, false).find("warning"), std::string::npos);
  close(c.out_fd);
  close(c.err_fd);
  // An address beyond it is warned of before listening: here TEST-NET-1 (RFC 5737), which no
  // machine has, so that nothing listens beyond 127.0.0.1 in a test.
  Child far = start_studio({t.tasks().string(), "--host", "192.0.2.1"});
  EXPECT_EQ(far.wait(30), 2);
  std::string said = read_for(far.err_fd, 2, false);
  EXPECT_NE(said.find("warning: the studio listens on 192.0.2.1, not only on this machine"), std::string::npos) << said;
  EXPECT_NE(said.find("cannot listen on 192.0.2.1"), std::string::npos) << said;
  close(far.out_fd);
  close(far.err_fd);

  Child bad = start_studio({(t.tasks() / "none").string()});
  EXPECT_EQ(bad.wait(30), 2);
  EXPECT_NE(read_for(bad.err_fd, 2, false).find("is not a folder"), std::string::npos);
  close(bad.out_fd);
  close(bad.err_fd);
}

}  // namespace
}  // namespace mnemo::testing
