// Faults one studio must survive (#28), each against the real server on 127.0.0.1 and bounded: a
// run deleted while it synthesizes, its synthesis child killed from outside, WebSocket clients that
// vanish mid-frame, a 100 MB body, an upload cut off halfway, slow-loris clients. After each the
// studio still serves the others, the file saved before is intact, and no child process or thread
// is left over (both counted in this process, which holds the studio).
#include <signal.h>
#include <sys/socket.h>

#include <fmt/format.h>

#include "stand_in.hpp"  // test::eventually
#include "studio_client.hpp"

namespace mnemo::testing {
namespace {

const std::string kSaved = "After each time you have sensed order, go to kitchen.\n";

class Faults : public StudioFixture {
 public:
  Faults() { server_options_.header_timeout = std::chrono::milliseconds(1000); }

  void SetUp() override {
    const int before = thread_count();
    StudioFixture::SetUp();
    ASSERT_EQ(call("PUT", "/api/file", json{{"path", "saved.spec"}, {"text", kSaved}, {"create", true}}).status, 200);
    // The count to come back to: this program's and the server's (which start as it serves).
    threads_ = before + server_options_.threads;
    ASSERT_TRUE(test::eventually([&] { return thread_count() == threads_; }, 10)) << thread_count();
  }

  // Syntheses that never end until killed: the children run `mnemo studio-child hold`, which
  // reads its input and waits (the same spawn, memory bound and parent watch as a synthesis).
  void stall_children() {
    const fs::path script = folder_.outside() / "stalling-mnemo";
    spit(script, "#!/bin/sh\nshift 2\nexec '" MNEMO_BINARY "' studio-child hold \"$@\"\n");
    fs::permissions(script, fs::perms::owner_all);
    studio::set_child_binary(script.string());
  }

  json restaurant_body(json more = json::object()) {
    json body{{"path", "restaurant/restaurant.spec"}, {"text", spec_text()}};
    body.update(more);
    return body;
  }

  // The studio after a fault: it serves, the saved file is as it was, and no child or thread is left.
  void expect_whole() {
    EXPECT_EQ(call("GET", "/api/files").status, 200);
    EXPECT_EQ(call("GET", "/api/file?path=saved.spec").j()["text"], kSaved);
    EXPECT_TRUE(test::eventually([] { return child_pids().empty(); }, 10)) << child_pids().size() << " children left";
    EXPECT_TRUE(test::eventually([&] { return thread_count() == threads_; }, 10))
        << thread_count() << " threads, " << threads_ << " before";
  }

  int threads_ = 0;
};

// A raw connection with its own timeouts, closed with a reset (no FIN: the peer sees it vanish).
struct RawSocket {
  net::io_context io;
  tcp::socket socket{io};
  explicit RawSocket(unsigned short port, int receive_buffer = 0) {
    socket.open(tcp::v4());
    if (receive_buffer > 0) socket.set_option(net::socket_base::receive_buffer_size(receive_buffer));
    socket.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
    set_timeouts(socket, 10);
  }
  bool send(const std::string& bytes) {
    return ::send(socket.native_handle(), bytes.data(), bytes.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(bytes.size());
  }
  // Whether the server has sent something (an answer) that is not read yet.
  bool answered() {
    char c = 0;
    return ::recv(socket.native_handle(), &c, 1, MSG_DONTWAIT | MSG_PEEK) > 0;
  }
  // Whether the server has closed its side (a read that finds the end, or an error).
  bool closed_by_peer() {
    char c = 0;
    const ssize_t n = ::recv(socket.native_handle(), &c, 1, MSG_DONTWAIT | MSG_PEEK);
    return n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK);
  }
  void reset() {
    beast::error_code ignored;
    socket.set_option(net::socket_base::linger(true, 0), ignored);
    socket.close(ignored);
  }
};

std::string upgrade_request(unsigned short port, const std::string& id) {
  return "GET /api/runs/" + id + "/live HTTP/1.1\r\nHost: " + host_of(port) + "\r\nAuthorization: token " + kTestToken +
         "\r\nConnection: Upgrade\r\nUpgrade: websocket\r\nSec-WebSocket-Version: 13\r\n"
         "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n\r\n";
}

TEST_F(Faults, ARunAnswersAtOnceAndDeletingItWhileItSynthesizesKillsItsChild) {
  stall_children();
  Reply r = call("POST", "/api/runs", restaurant_body());
  ASSERT_EQ(r.status, 200) << r.body;  // answered although its synthesis never ends
  EXPECT_EQ(r.j()["state"], "synthesizing");
  const std::string id = r.j()["run"];
  ASSERT_TRUE(test::eventually([] { return child_pids().size() == 1; }, 10));
  EXPECT_EQ(call("GET", "/api/runs/" + id).j()["state"], "synthesizing");
  LiveClient live(port(), id);
  EXPECT_EQ(live.next()["state"], "synthesizing");
  live.send({{"type", "pause"}});
  auto error = live.read_until([](const json& m) { return m["type"] == "error"; }, 10);
  ASSERT_TRUE(error);
  EXPECT_NE((*error)["message"].get<std::string>().find("still synthesizing"), std::string::npos) << *error;
  EXPECT_EQ(call("GET", "/api/runs/" + id + "/trace.jsonl").status, 409);
  EXPECT_EQ(call("DELETE", "/api/runs/" + id).status, 200);
  EXPECT_TRUE(live.read_until([](const json& m) { return m["type"] == "end"; }, 10));
  EXPECT_EQ(call("GET", "/api/runs/" + id).status, 404);
  expect_whole();
}

TEST_F(Faults, ASynthesisChildKilledMidWayFailsItsRunAndTheStudioGoesOn) {
  stall_children();
  Reply r = call("POST", "/api/runs", restaurant_body());
  ASSERT_EQ(r.status, 200) << r.body;
  const std::string id = r.j()["run"];
  ASSERT_TRUE(test::eventually([] { return child_pids().size() == 1; }, 10));
  LiveClient live(port(), id);
  EXPECT_EQ(live.next()["state"], "synthesizing");
  ::kill(child_pids().front(), SIGKILL);
  auto failed = live.read_until([](const json& m) { return m["type"] == "status" && m["state"] == "failed"; }, 30);
  ASSERT_TRUE(failed) << "the page was not told";
  json run = wait_run(id, 30);
  EXPECT_EQ(run["state"], "failed");
  EXPECT_EQ(run["status"], 500);
  EXPECT_NE(run["error"]["message"].get<std::string>().find("ended without an answer"), std::string::npos) << run;
  // The next run synthesizes for real and runs.
  studio::set_child_binary(MNEMO_BINARY);
  json next = start_and_wait(restaurant_body({{"speed", 50}}));
  EXPECT_EQ(next["state"], "running") << next;
  EXPECT_EQ(call("DELETE", "/api/runs/" + next["run"].get<std::string>()).status, 200);
  EXPECT_EQ(call("DELETE", "/api/runs/" + id).status, 200);
  expect_whole();
}

TEST_F(Faults, WebSocketClientsThatVanishMidFrameLeaveTheOthersTheirFrames) {
  json run = start_and_wait(restaurant_body({{"speed", 50}}));
  ASSERT_EQ(run["state"], "running") << run;
  const std::string id = run["run"];
  LiveClient watcher(port(), id);
  for (int round = 0; round < 10; ++round) {
    {  // Half a frame from the client (a masked text frame announcing 1000 bytes, 10 sent), then gone.
      RawSocket half(port());
      ASSERT_TRUE(half.send(upgrade_request(port(), id)));
      ASSERT_TRUE(half.send(std::string("\x81\xfe\x03\xe8" "abcd" "0123456789", 18)));
      half.reset();
    }
    {  // A client that reads nothing while frames come (a small receive window fills), then gone.
      RawSocket stalled(port(), 4096);
      ASSERT_TRUE(stalled.send(upgrade_request(port(), id)));
      std::this_thread::sleep_for(std::chrono::milliseconds(100));  // frames on the way to it
      stalled.reset();
    }
  }
  // The watcher still gets fresh frames, and the run still answers.
  auto now = watcher.read_until([](const json& m) { return m["type"] == "step"; }, 10);
  ASSERT_TRUE(now);
  const double t = (*now)["t"];
  EXPECT_TRUE(watcher.read_until([&](const json& m) { return m["type"] == "step" && m["t"].get<double>() > t + 2; }, 10));
  EXPECT_EQ(call("GET", "/api/runs/" + id + "/summary.json").status, 200);
  EXPECT_EQ(call("DELETE", "/api/runs/" + id).status, 200);
  expect_whole();
}

TEST_F(Faults, A100MegabyteBodyIsRefusedAndAnUploadCutOffChangesNothing) {
  const std::string head = "PUT /api/file HTTP/1.1\r\nHost: " + host_of(port()) + "\r\nAuthorization: token " + kTestToken +
                           "\r\nContent-Type: application/json\r\n";
  const std::string start = R"({"path": "saved.spec", "create": false, "text": ")";
  const std::string megabyte(1 << 20, 'x');
  for (bool chunked : {false, true}) {
    RawSocket upload(port());
    ASSERT_TRUE(upload.send(head + (chunked ? "Transfer-Encoding: chunked\r\n\r\n" : "Content-Length: 104857600\r\n\r\n")));
    // Up to 100 MB, until the answer is there (the server reads and drops the rest for a while
    // after answering, then closes; a client still sending then would lose the answer to a reset).
    bool cut = false;
    for (int mb = 0; mb < 100 && !cut && !upload.answered(); ++mb) {
      std::string piece = mb == 0 ? start + megabyte.substr(start.size()) : megabyte;
      if (chunked) piece = fmt::format("{:x}\r\n{}\r\n", piece.size(), piece);
      cut = !upload.send(piece);
      if (mb == 50) {
        EXPECT_EQ(call("GET", "/api/files").status, 200) << "another client waits for the upload";
      }
    }
    beast::flat_buffer buffer;
    http::response<http::string_body> response;
    beast::error_code ec;
    http::read(upload.socket, buffer, response, ec);
    EXPECT_FALSE(ec) << ec.message();
    EXPECT_EQ(response.result_int(), 413u) << (chunked ? "chunked" : "with its length");
  }
  {  // A legitimate upload that stops halfway: the file is not touched.
    RawSocket upload(port());
    const std::string body = json{{"path", "saved.spec"}, {"text", std::string(1 << 20, 'y')}}.dump();
    ASSERT_TRUE(upload.send(head + "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body.substr(0, body.size() / 2)));
    upload.reset();
  }
  expect_whole();
}

TEST_F(Faults, SlowLorisClientsAreCutOffAndTheOthersServed) {
  // 40 clients sending their headers a byte at a time; the studio gives headers 1 s here (10 s by default).
  std::vector<std::unique_ptr<RawSocket>> slow;
  for (int i = 0; i < 40; ++i) {
    slow.push_back(std::make_unique<RawSocket>(port()));
    ASSERT_TRUE(slow.back()->send("GET /api/files HTTP/1.1\r\nHost: " + host_of(port()) + "\r\n"));
  }
  auto all_closed = [&] {
    return std::all_of(slow.begin(), slow.end(), [](const auto& s) { return s->closed_by_peer(); });
  };
  int served = 0;
  auto end = std::chrono::steady_clock::now() + std::chrono::seconds(15);
  while (!all_closed() && std::chrono::steady_clock::now() < end) {
    for (auto& s : slow)
      if (!s->closed_by_peer()) s->send("X");
    if (call("GET", "/api/files").status == 200) ++served;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  EXPECT_TRUE(all_closed()) << "slow clients still connected";
  EXPECT_GT(served, 0);
  for (auto& s : slow) s->reset();
  expect_whole();
}

}  // namespace
}  // namespace mnemo::testing
