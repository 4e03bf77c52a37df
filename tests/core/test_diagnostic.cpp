// The one renderer of user-facing errors (diag/diagnostic.hpp).
#include <gtest/gtest.h>

#include "diag/diagnostic.hpp"

using namespace mnemo;

TEST(Diagnostic, RendersTheLocationCaretAndNotes) {
  Diagnostic d{Severity::Error, {"spec.spec", 12, 7, 6, "visit kichen"}, "unknown region 'kichen'", {"did you mean 'kitchen'?"}};
  EXPECT_EQ(render(d, "mnemo"),
            "spec.spec:12:7: error: unknown region 'kichen'\n"
            "    visit kichen\n"
            "          ^~~~~~\n"
            "note: did you mean 'kitchen'?\n");
}

// An error of no file names the tool instead, as Clang's "clang: error: no input files".
TEST(Diagnostic, AnErrorOfNoFileNamesTheTool) {
  Diagnostic d{Severity::Error, {}, "--duration 1e+12 is too long", {"expected at most 50000 s"}};
  EXPECT_EQ(render(d, "mnemo"), "mnemo: error: --duration 1e+12 is too long\nnote: expected at most 50000 s\n");
  EXPECT_EQ(render(d), "error: --duration 1e+12 is too long\nnote: expected at most 50000 s\n");
  d.where = SourceLocation::whole_file("map.regions");
  EXPECT_EQ(render(d, "mnemo").rfind("map.regions: error: ", 0), 0u);
}
