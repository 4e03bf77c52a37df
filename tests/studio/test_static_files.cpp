// The page's files: content types by extension, folders mean their index.html (no listing), and
// nothing outside the web folder is served.
#include <gtest/gtest.h>

#include "studio/static_files.hpp"
#include "studio_client.hpp"

namespace mnemo::testing {
namespace {

TEST(StaticFiles, ServesTheBuiltPageWithItsContentTypes) {
  TempFolder t;
  fs::path web = t.outside() / "web";
  spit(web / "index.html", "<html>page</html>");
  spit(web / "assets" / "app.js", "console.log(1)");
  spit(web / "assets" / "style.css", "body{}");
  spit(web / "assets" / "index.html", "inner");
  spit(t.outside() / "secret.txt", "secret");
  fs::create_symlink(t.outside() / "secret.txt", web / "leak.txt");
  auto get = [&](const std::string& p) { return studio::serve_static(web, p); };
  EXPECT_EQ(get("/").body, "<html>page</html>");
  EXPECT_EQ(get("/").content_type, "text/html; charset=utf-8");
  EXPECT_EQ(get("/assets/app.js").content_type, "text/javascript; charset=utf-8");
  EXPECT_EQ(get("/assets/style.css").content_type, "text/css; charset=utf-8");
  EXPECT_EQ(get("/assets/").body, "inner");  // a folder's index, never a listing
  EXPECT_EQ(get("/none.js").status, 404);
  EXPECT_EQ(get("/../secret.txt").status, 403);
  EXPECT_EQ(get("/leak.txt").status, 403);
  EXPECT_EQ(studio::content_type_of("a.svg"), "image/svg+xml");
  EXPECT_EQ(studio::content_type_of("a.unknown"), "application/octet-stream");
}

}  // namespace
}  // namespace mnemo::testing
