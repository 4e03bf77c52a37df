// The studio's files API and its guards: listing, reading and atomic writing inside FOLDER only;
// 403 for paths that lead out, 413 past the body limit, 400 for malformed requests; never a crash.
#include "studio_client.hpp"

namespace mnemo::testing {
namespace {

using Files = StudioFixture;

TEST_F(Files, ListsTheTasksRegionsAndScenariosOfTheFolder) {
  Reply r = call("GET", "/api/files");
  ASSERT_EQ(r.status, 200) << r.body;
  json j = r.j();
  EXPECT_EQ(j["root"], "tasks");
  EXPECT_NE(std::find(j["specs"].begin(), j["specs"].end(), "restaurant/restaurant.spec"), j["specs"].end());
  EXPECT_NE(std::find(j["regions"].begin(), j["regions"].end(), "restaurant/restaurant.regions"), j["regions"].end());
  EXPECT_NE(std::find(j["scenarios"].begin(), j["scenarios"].end(), "restaurant/story.json"), j["scenarios"].end());
}

TEST_F(Files, WritesAreReadBackWholeAndLeaveNoTemporaryFile) {
  // Random texts (ASCII, UTF-8, newlines, empty) against the file itself as the oracle.
  std::mt19937 random(7);
  const std::vector<std::string> pieces = {"a", "Go to kitchen.", "\n", "\t", "é", "漢", " ", "\"", "\\", "{}"};
  for (int round = 0; round < 20; ++round) {
    std::string text;
    for (int k = static_cast<int>(random() % 200); k > 0; --k) text += pieces[random() % pieces.size()];
    std::string path = round % 2 ? "restaurant/notes.txt" : "new/folder/t.spec";
    Reply put = call("PUT", "/api/file", json{{"path", path}, {"text", text}});
    ASSERT_EQ(put.status, 200) << put.body;
    EXPECT_EQ(put.j()["bytes"], text.size());
    EXPECT_EQ(slurp(folder_.tasks() / path), text);
    Reply get = call("GET", "/api/file?path=" + path);
    ASSERT_EQ(get.status, 200);
    EXPECT_EQ(get.j()["text"], text);
  }
  for (const auto& e : fs::recursive_directory_iterator(folder_.tasks()))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
}

TEST_F(Files, CreateRefusesAnExistingFile) {
  Reply r = call("PUT", "/api/file", json{{"path", "restaurant/restaurant.spec"}, {"text", "x"}, {"create", true}});
  EXPECT_EQ(r.status, 409) << r.body;
  EXPECT_NE(spec_text(), "x");
  r = call("PUT", "/api/file", json{{"path", "restaurant/copy.spec"}, {"text", "y"}, {"create", true}});
  EXPECT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(call("GET", "/api/file?path=restaurant%2Fcopy.spec").j()["text"], "y");
}

TEST_F(Files, PathsOutOfTheFolderAre403WithAMessage) {
  spit(folder_.outside() / "secret.txt", "secret");
  fs::create_directory_symlink(folder_.outside(), folder_.tasks() / "out");
  fs::create_symlink(folder_.outside() / "secret.txt", folder_.tasks() / "link.spec");
  for (std::string path : {"../secret.txt", "restaurant/../../secret.txt", "/etc/passwd", "out/secret.txt", "link.spec",
                           "%2E%2E/secret.txt"}) {
    Reply get = call("GET", "/api/file?path=" + path);
    EXPECT_EQ(get.status, 403) << path << ": " << get.body;
    EXPECT_FALSE(get.j()["error"]["message"].get<std::string>().empty());
    std::string decoded = path == "%2E%2E/secret.txt" ? "../secret.txt" : path;
    Reply put = call("PUT", "/api/file", json{{"path", decoded}, {"text", "overwritten"}});
    EXPECT_EQ(put.status, 403) << path << ": " << put.body;
  }
  EXPECT_EQ(slurp(folder_.outside() / "secret.txt"), "secret");
  // The listing does not follow the links out either.
  std::string listing = call("GET", "/api/files").body;
  EXPECT_EQ(listing.find("secret"), std::string::npos);
  EXPECT_EQ(listing.find("link.spec"), std::string::npos);
}

TEST_F(Files, MissingFilesAre404AndFoldersAre400) {
  EXPECT_EQ(call("GET", "/api/file?path=restaurant/none.spec").status, 404);
  EXPECT_EQ(call("GET", "/api/file?path=restaurant").status, 400);
  EXPECT_EQ(call("GET", "/api/file").status, 400);
  EXPECT_EQ(call("GET", "/api/file?path=%zz").status, 400);
}

TEST_F(Files, BodiesOverFourMiBAre413AndJustUnderAreRead) {
  std::string big(std::size_t{4} << 20, 'a');
  Reply over = call("PUT", "/api/file", json{{"path", "big.txt"}, {"text", big}});
  EXPECT_EQ(over.status, 413) << over.body.substr(0, 200);
  EXPECT_FALSE(fs::exists(folder_.tasks() / "big.txt"));
  big.resize((std::size_t{4} << 20) - 100);
  Reply under = call("PUT", "/api/file", json{{"path", "big.txt"}, {"text", big}});
  EXPECT_EQ(under.status, 200) << under.body.substr(0, 200);
  // The server goes on answering.
  EXPECT_EQ(call("GET", "/api/files").status, 200);
}

TEST_F(Files, MalformedRequestsAre400WithAMessage) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"/api/compile", "{bad"},
      {"/api/compile", "[1, 2]"},
      {"/api/compile", ""},
      {"/api/compile", R"({"path": 3, "text": ""})"},
      {"/api/compile", R"({"path": "restaurant/restaurant.spec"})"},
      {"/api/compile", R"({"path": "restaurant/restaurant.spec", "text": "", "stay_there": "yes"})"},
      {"/api/synthesize", R"({"path": "restaurant/restaurant.spec", "text": 1})"},
      {"/api/runs", R"({"path": "restaurant/restaurant.spec", "text": "", "speed": 500})"},
  };
  for (const auto& [target, body] : bad) {
    Reply r = call("POST", target, body);
    EXPECT_EQ(r.status, 400) << target << " " << body << ": " << r.body;
    EXPECT_FALSE(r.j()["error"]["message"].get<std::string>().empty()) << body;
  }
  Reply r = call("PUT", "/api/file", std::string(R"({"path": "a.txt", "text": "x", "create": 1})"));
  EXPECT_EQ(r.status, 400);
  r = call("PUT", "/api/regions", std::string(R"({"path": "a.regions", "regions": [{"name": "r", "points": [[0, 0]]}]})"));
  EXPECT_EQ(r.status, 400);
}

TEST_F(Files, MalformedHttpIs400AndUnknownEndpointsAre404) {
  tcp::socket socket = connect();
  std::string garbage = "HELLO THERE\r\n\r\n";
  net::write(socket, net::buffer(garbage));
  beast::flat_buffer buffer;
  http::response<http::string_body> response;
  http::read(socket, buffer, response);
  EXPECT_EQ(response.result_int(), 400u);
  EXPECT_EQ(call("GET", "/api/nothing").status, 404);
  EXPECT_EQ(call("DELETE", "/api/files").status, 405);
  EXPECT_EQ(call("GET", "/api/jobs/j999").status, 404);
  EXPECT_EQ(call("GET", "/api/runs/r999/trace.jsonl").status, 404);
}

TEST_F(Files, WithoutThePageTheRootSaysSoAndFilesAre404) {
  Reply root = call("GET", "/");
  EXPECT_EQ(root.status, 200);
  EXPECT_NE(root.body.find("not built"), std::string::npos);
  EXPECT_EQ(root.content_type.rfind("text/html", 0), 0u);
  EXPECT_EQ(call("GET", "/assets/app.js").status, 404);
}

}  // namespace
}  // namespace mnemo::testing
