// Who may use the studio (studio/request_guard.hpp), over real HTTP on 127.0.0.1 with the headers a
// page elsewhere, a DNS rebinding or a script would send: without the secret, with a Host that
// does not name the studio, or from another Origin, nothing is served and nothing changes (no file
// written, no run started, no WebSocket opened); the secret is accepted as the cookie the studio
// sets, as ?token= and as the Authorization header.
#include <map>

#include "studio_client.hpp"

namespace mnemo::testing {
namespace {

using Guard = StudioFixture;

// One request with exactly the headers given (no Host unless given).
HttpReply raw(unsigned short port, const std::string& method, const std::string& target,
              const std::map<std::string, std::string>& headers, const std::string& body = "") {
  net::io_context io;
  tcp::socket socket(io);
  socket.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
  set_timeouts(socket, 30);
  return http_exchange(socket, method, target, HttpHeaders(headers.begin(), headers.end()), body);
}

// The status of a WebSocket upgrade to `target` with these headers and the studio's Host unless
// given (101 when it was accepted).
int upgrade(unsigned short port, const std::string& target, std::map<std::string, std::string> headers) {
  headers.try_emplace("Host", host_of(port));
  headers.insert({{"Connection", "Upgrade"}, {"Upgrade", "websocket"}, {"Sec-WebSocket-Version", "13"},
                  {"Sec-WebSocket-Key", "dGhlIHNhbXBsZSBub25jZQ=="}});
  return raw(port, "GET", target, headers).status;
}

const std::string kAuth = "token " + kTestToken;

TEST_F(Guard, WithoutTheSecretNothingIsServedAndNothingChanges) {
  const std::string host = host_of(port());
  const std::string before = spec_text();
  const json put = {{"path", "restaurant/restaurant.spec"}, {"text", "pwned"}};
  const json create = {{"path", "pwned.spec"}, {"text", "pwned"}, {"create", true}};
  const json run = {{"path", "restaurant/restaurant.spec"}, {"text", before}};
  for (const std::string& secret : std::vector<std::string>{"", "token wrong", "token " + kTestToken.substr(1) + "0"}) {
    std::map<std::string, std::string> h{{"Host", host}, {"Content-Type", "application/json"}};
    if (!secret.empty()) h["Authorization"] = secret;
    EXPECT_EQ(raw(port(), "GET", "/api/files", h).status, 403) << secret;
    EXPECT_EQ(raw(port(), "GET", "/api/file?path=restaurant/restaurant.spec", h).status, 403);
    EXPECT_EQ(raw(port(), "PUT", "/api/file", h, put.dump()).status, 403);
    EXPECT_EQ(raw(port(), "PUT", "/api/file", h, create.dump()).status, 403);
    EXPECT_EQ(raw(port(), "POST", "/api/runs", h, run.dump()).status, 403);
    EXPECT_EQ(raw(port(), "POST", "/api/synthesize", h, run.dump()).status, 403);
    EXPECT_EQ(raw(port(), "GET", "/", h).status, 403);
    EXPECT_EQ(raw(port(), "GET", "/?token=" + kTestToken.substr(2), h).status, 403);
  }
  EXPECT_EQ(spec_text(), before);
  EXPECT_FALSE(fs::exists(folder_.tasks() / "pwned.spec"));
  EXPECT_EQ(call("GET", "/api/runs/r1").status, 404);  // no run was started
  EXPECT_EQ(call("GET", "/api/jobs/j1").status, 404);  // nor a synthesis
  // The refusal comes before the body is read: a body over the limit is refused as such.
  Reply big = [&] {
    HttpReply r = raw(port(), "PUT", "/api/file", {{"Host", host}}, std::string(5 << 20, 'x'));
    return Reply{r.status, r.body, {}};
  }();
  EXPECT_EQ(big.status, 403);
  EXPECT_NE(big.j()["error"]["message"].get<std::string>().find("?token="), std::string::npos) << big.body;
}

TEST_F(Guard, TheSecretIsAcceptedAsTheCookieTheStudioSetsAsTokenAndAsAuthorization) {
  const std::string host = host_of(port());
  HttpReply first = raw(port(), "GET", "/?token=" + kTestToken + "&open=restaurant/restaurant.spec", {{"Host", host}});
  EXPECT_EQ(first.status, 200);
  const std::string cookie = "mnemo_token_" + std::to_string(port()) + "=" + kTestToken;
  EXPECT_EQ(first.set_cookie, cookie + "; Path=/; HttpOnly; SameSite=Strict");
  EXPECT_EQ(raw(port(), "GET", "/api/files", {{"Host", host}, {"Cookie", "other=1; " + cookie}}).status, 200);
  EXPECT_EQ(raw(port(), "GET", "/api/files", {{"Host", host}, {"Cookie", cookie}}).set_cookie, "");  // set once
  EXPECT_EQ(raw(port(), "GET", "/api/files?token=" + kTestToken, {{"Host", host}}).status, 200);
  EXPECT_EQ(raw(port(), "GET", "/api/files", {{"Host", host}, {"Authorization", kAuth}}).status, 200);
  // Another studio's cookie (another port) is not this one's.
  EXPECT_EQ(raw(port(), "GET", "/api/files", {{"Host", host}, {"Cookie", "mnemo_token_1=" + kTestToken}}).status, 403);
}

TEST_F(Guard, AHostThatDoesNotNameTheStudioIsRefused) {
  const std::string p = std::to_string(port());
  for (const std::string& host : std::vector<std::string>{"127.0.0.1:" + p, "localhost:" + p, "LocalHost:" + p, "[::1]:" + p})
    EXPECT_EQ(raw(port(), "GET", "/api/files", {{"Host", host}, {"Authorization", kAuth}}).status, 200) << host;
  for (const std::string& host : std::vector<std::string>{"evil.example:" + p, "127.0.0.1", "127.0.0.1:1", "localhost.evil.example:" + p,
                                                         "127.0.0.2:" + p, ":" + p, ""}) {
    HttpReply r = raw(port(), "PUT", "/api/file", {{"Host", host}, {"Authorization", kAuth}},
                     json{{"path", "pwned.spec"}, {"text", "x"}, {"create", true}}.dump());
    EXPECT_EQ(r.status, 403) << "'" << host << "'";
  }
  EXPECT_FALSE(fs::exists(folder_.tasks() / "pwned.spec"));
  EXPECT_EQ(raw(port(), "GET", "/api/files", {{"Authorization", kAuth}}).status, 403);  // no Host at all
}

TEST_F(Guard, AnotherOriginIsRefusedEvenWithTheSecret) {
  const std::string host = host_of(port());
  const std::string before = spec_text();
  // The simple request any page can send without a CORS preflight.
  for (const std::string& origin : std::vector<std::string>{"http://evil.example", "null", "http://127.0.0.1:" + std::to_string(port() + 1),
                                                           "http://localhost:" + std::to_string(port()), "https://" + host}) {
    std::map<std::string, std::string> h{{"Host", host}, {"Origin", origin}, {"Content-Type", "text/plain"}, {"Authorization", kAuth}};
    EXPECT_EQ(raw(port(), "POST", "/api/runs", h, json{{"path", "restaurant/restaurant.spec"}, {"text", before}}.dump()).status, 403) << origin;
    EXPECT_EQ(raw(port(), "PUT", "/api/file", h, json{{"path", "pwned.spec"}, {"text", "x"}, {"create", true}}.dump()).status, 403);
    EXPECT_EQ(raw(port(), "PUT", "/api/file", h, json{{"path", "restaurant/restaurant.spec"}, {"text", "x"}}.dump()).status, 403);
  }
  EXPECT_EQ(spec_text(), before);
  EXPECT_FALSE(fs::exists(folder_.tasks() / "pwned.spec"));
  EXPECT_EQ(call("GET", "/api/runs/r1").status, 404);
  // The studio's own page is welcome.
  HttpReply own = raw(port(), "PUT", "/api/file", {{"Host", host}, {"Origin", "http://" + host}, {"Authorization", kAuth}},
                     json{{"path", "mine.spec"}, {"text", "x"}, {"create", true}}.dump());
  EXPECT_EQ(own.status, 200) << own.body;
}

TEST_F(Guard, TheLiveWebSocketNeedsTheSecretTheHostAndTheOrigin) {
  Reply r = call("POST", "/api/runs", json{{"path", "restaurant/restaurant.spec"}, {"text", spec_text()}, {"speed", 1}});
  ASSERT_EQ(r.status, 200) << r.body;
  const std::string target = "/api/runs/" + r.j()["run"].get<std::string>() + "/live";
  const std::string host = host_of(port()), own = "http://" + host;
  EXPECT_EQ(upgrade(port(), target, {{"Origin", own}}), 403);
  EXPECT_EQ(upgrade(port(), target, {{"Origin", own}, {"Authorization", "token nope"}}), 403);
  EXPECT_EQ(upgrade(port(), target, {{"Origin", "http://evil.example"}, {"Authorization", kAuth}}), 403);
  EXPECT_EQ(upgrade(port(), target, {{"Host", "evil.example:" + std::to_string(port())}, {"Authorization", kAuth}}), 403);
  EXPECT_EQ(upgrade(port(), target, {{"Origin", own}, {"Authorization", kAuth}}), 101);
  EXPECT_EQ(upgrade(port(), target + "?token=" + kTestToken, {{"Origin", own}}), 101);
  EXPECT_EQ(upgrade(port(), target, {{"Origin", own}, {"Cookie", "mnemo_token_" + std::to_string(port()) + "=" + kTestToken}}), 101);
  EXPECT_EQ(call("DELETE", "/api/runs/" + r.j()["run"].get<std::string>()).status, 200);
}

}  // namespace
}  // namespace mnemo::testing
