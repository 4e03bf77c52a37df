// Bad input and bad usage: every case is one located message on stderr (file:line[:column], or the
// file alone where the whole file is at fault), exit 2, nothing on stdout, and no output file.
#include "cli_runner.hpp"

using mnemo::testing::CliTest;
using mnemo::testing::CliRun;

namespace {

struct BadSpec {
  const char* what;
  const char* text;
  const char* location;  // the message starts with this
  const char* message;   // and contains this
};

const BadSpec kBadSpecs[] = {
    {"truncated file", "[INPUT]\na\n[OUTPUT]\nb\n[SYS_TRANS]\n& a", "bad.slugsin:6:4:", "ends too early"},
    {"unknown variable", "[INPUT]\na\n[OUTPUT]\nb\n[SYS_LIVENESS]\n| a bb\n", "bad.slugsin:6:5:",
     "unknown proposition 'bb'"},
    {"primed output in ENV_TRANS", "[INPUT]\na\n[OUTPUT]\nb\n[ENV_TRANS]\n| a' b'\n", "bad.slugsin:6:6:",
     "primed output 'b' may not appear in [ENV_TRANS]"},
    {"primed input in SYS_INIT", "[INPUT]\na\n[OUTPUT]\nb\n[SYS_INIT]\na'\n", "bad.slugsin:6:1:",
     "may not appear in [SYS_INIT]"},
    {"missing section", "[INPUT]\na\n[SYS_LIVENESS]\na\n", "bad.slugsin: error:", "missing section [OUTPUT]"},
    {"stray token", "[INPUT]\na\n[OUTPUT]\nb\n[SYS_TRANS]\n| a b a\n", "bad.slugsin:6:7:", "stray token"},
    {"unknown section", "[INPUT]\na\n[OUTPUT]\nb\n[SYS_TRANSITIONS]\n", "bad.slugsin:5:1:", "unknown section"},
};

}  // namespace

TEST_F(CliTest, BadSpecificationsAreLocated) {
  for (const BadSpec& bad : kBadSpecs) {
    write("bad.slugsin", bad.text);
    for (const char* command : {"synth bad.slugsin --aut out.aut --json out.json", "synth bad.slugsin",
                                "verify bad.slugsin c.aut"}) {
      CliRun r = mnemo(command);
      EXPECT_EQ(r.exit_code, 2) << bad.what << ": " << command;
      EXPECT_EQ(r.out, "") << bad.what;
      EXPECT_EQ(r.err.rfind(bad.location, 0), 0u) << bad.what << ":\n" << r.err;
      EXPECT_NE(r.err.find(bad.message), std::string::npos) << bad.what << ":\n" << r.err;
    }
    EXPECT_FALSE(exists("out.aut") || exists("out.json")) << bad.what;
    EXPECT_EQ(file_count(), 1u) << bad.what;  // no temporary left over either
  }
}

TEST_F(CliTest, MissingFilesAndUnknownFormats) {
  CliRun r = mnemo("synth nothing.slugsin --aut out.aut");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("nothing.slugsin: error: cannot read file", 0), 0u) << r.err;
  EXPECT_FALSE(exists("out.aut"));

  write("task.txt", "[INPUT]\n[OUTPUT]\n");
  r = mnemo("synth task.txt");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("task.txt: error: unknown specification format", 0), 0u) << r.err;

  r = mnemo("verify " + example("two_rooms.slugsin") + " missing.aut");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("missing.aut: error: cannot read file", 0), 0u) << r.err;

  r = mnemo("synth " + example("two_rooms.slugsin") + " --aut no/such/folder/c.aut");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err.rfind("no/such/folder/c.aut: error: cannot write file", 0), 0u) << r.err;
}

TEST_F(CliTest, BadControllersAreLocated) {
  const std::string spec = example("two_rooms.slugsin");
  write("cut.aut", "State 0 with rank 0 -> <person:0, kitchen:0, camera:0>\n\tWith successors : 0, 1\n"
                   "State 1 with rank 0 -> <person:1, kitchen:0, cam");
  CliRun r = mnemo("verify " + spec + " cut.aut");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err.rfind("cut.aut:3:", 0), 0u) << r.err;

  write("cols.aut", "State 0 with rank 0 -> <person:0, kitchn:0, camera:0>\n\tWith successors : 0\n");
  r = mnemo("verify " + spec + " cols.aut");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("cols.aut:1:24: error: output 'kitchen'", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("'kitchn'"), std::string::npos) << r.err;
}

TEST_F(CliTest, BadUsageExitsTwo) {
  const std::string spec = example("two_rooms.slugsin");
  for (const std::string& args : {std::string(""), std::string("synth"), std::string("frobnicate"),
                                  "synth " + spec + " --no-such-option", "synth " + spec + " --semantics sloppy",
                                  "synth " + spec + " --aut c.aut --realizability-only", "verify " + spec,
                                  "synth " + spec + " extra.slugsin", "synth " + spec + " --aut - --json -",
                                  "compile " + example("restaurant/restaurant.spec") + " --decomposed no-such-folder"}) {
    CliRun r = mnemo(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(r.out, "") << args;
    EXPECT_EQ(r.err.rfind("mnemo: error: ", 0), 0u) << args << ":\n" << r.err;
  }
  EXPECT_EQ(file_count(), 0u);
  CliRun r = mnemo("synht " + spec);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown command 'synht'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("did you mean 'synth'?"), std::string::npos) << r.err;
}

// A --duration past what one run may hold is refused before the (long) synthesis, as a usage error.
TEST_F(CliTest, SimulateRefusesATooLongDurationBeforeSynthesis) {
  CliRun r = mnemo("simulate " + example("restaurant/restaurant.spec") + " --scenario " +
                   example("restaurant/story.json") + " --duration 1e12 --out run");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");  // no "RESULT:": nothing was synthesized
  EXPECT_EQ(r.err.rfind("mnemo: error: --duration 1e+12 is too long: 2e+13 ticks", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("note: expected at most"), std::string::npos) << r.err;
  EXPECT_EQ(file_count(), 0u);
}
