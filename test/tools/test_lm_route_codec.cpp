// lm_route encode, decode and stats --wire run as a user runs them: bytes in and out, exit status.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "lm_nav/core/route_codec.h"
#include "lm_nav/lab/route_io.h"
#include "lm_nav_test/random_route.h"
#include "lm_nav_test/run_tool.h"

namespace
{
const std::string kExe = LM_ROUTE_EXE;
const std::string kFixtures = LM_NAV_TEST_FIXTURES;
const std::string kCompact = kFixtures + "/routes/compact/";

using lm_nav::test::slurp;
using Result = lm_nav::test::ToolResult;

Result run(const std::string& args, const std::string& input = "")
{
  return lm_nav::test::runTool(kExe, args, input);
}

std::string csvOf(const lm_nav::core::PackedRoute& route)
{
  std::ostringstream out;
  lm_nav::lab::writeRecords(out, route.records());
  return out.str();
}

/// CSV -> encode -> decode -> CSV, through the tool's standard input and output.
void expectToolRoundTrip(const std::string& csv, const std::string& label)
{
  const Result enc = run("encode", csv);
  ASSERT_EQ(enc.status, 0) << label << ": " << enc.err;
  EXPECT_EQ(enc.err, "");
  EXPECT_EQ(enc.out.substr(0, 3), std::string("LR\x01", 3)) << label;
  const Result dec = run("decode -", enc.out);
  ASSERT_EQ(dec.status, 0) << label << ": " << dec.err;
  EXPECT_EQ(dec.out, csv) << label;
}

TEST(LmRouteCodec, EncodeThenDecodeGivesTheRecordsBack)
{
  expectToolRoundTrip(csvOf(lm_nav::core::PackedRoute()), "empty route");
  // A few seeded routes: each takes two processes; the codec's own tests run thousands.
  for (uint64_t seed = 1; seed <= 8; ++seed)
    expectToolRoundTrip(csvOf(lm_nav::test::randomRoute(seed)), "seed " + std::to_string(seed));
  std::vector<lm_nav::core::RouteRecord> records;
  for (int i = 0; i < 5000; ++i)
    records.push_back({2 * i, lm_nav::core::Direction::FL, 2 * i + i % 3, lm_nav::core::Direction::R,
                       "lm_" + std::to_string(i % 50)});
  expectToolRoundTrip(csvOf(lm_nav::core::PackedRoute(records)), "5000 records");
}

TEST(LmRouteCodec, ThePaperExampleAsAFixture)
{
  const std::string packed = slurp(kFixtures + "/routes/paper_example.packed.csv");
  Result r = run("encode --target food '" + kFixtures + "/routes/paper_example.packed.csv'");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, slurp(kCompact + "paper_example.lrt"));
  r = run("decode '" + kCompact + "paper_example.lrt'");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "# target: food\n" + packed);
  // The comment is ignored when the output is read back as records.
  r = run("encode", r.out);
  EXPECT_EQ(r.out, run("encode", packed).out);
}

struct Damaged
{
  const char* file;
  const char* message;
};

class LmRouteDamagedInput : public ::testing::TestWithParam<Damaged>
{
};

TEST_P(LmRouteDamagedInput, IsRefusedWithOneMessageAndNoOutput)
{
  const Damaged d = GetParam();
  const std::string path = kCompact + d.file;
  Result r = run("decode '" + path + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, path + ": " + d.message + "\n");
  r = run("decode", slurp(path));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, std::string("standard input: ") + d.message + "\n");
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures, LmRouteDamagedInput,
    ::testing::Values(Damaged{"bad_crc.lrt", "bad CRC: stored 0xb45164e3, computed 0x2ba5ec75"},
                      Damaged{"bad_magic.lrt", "bad magic 0x50 0x4b (expected 0x4c 0x52, \"LR\")"},
                      Damaged{"empty.lrt", "truncated at byte 0: the magic at byte 0 needs 1 more"},
                      Damaged{"trailing_bytes.lrt", "1 bytes after the end of the route at byte 53"},
                      Damaged{"truncated.lrt", "truncated at byte 40: the header declares 53 bytes"},
                      Damaged{"unknown_version.lrt", "unknown version 2 (this build reads version 1)"}));

TEST(LmRouteCodec, TextGivenToDecodeIsNotARoute)
{
  const Result r = run("decode", "first_step,first_dir,last_step,last_dir,colour\n");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "standard input: bad magic 0x66 0x69 (expected 0x4c 0x52, \"LR\")\n");
}

TEST(LmRouteCodec, InputOverTheLimitIsRefused)
{
  const std::string big = lm_nav::test::processTempDir() + "lm_route_big.lrt";
  std::ofstream(big) << std::string(lm_nav::core::kRouteMaxBytes + 1, 'L');
  const Result r = run("decode '" + big + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, big + ": more than the limit of 16777216 bytes\n");
  std::remove(big.c_str());
}

TEST(LmRouteCodec, EncodeRefusesBadRecordsAndWhatTheFormatCannotCarry)
{
  Result r = run("encode", "1,F,4,R,a\n1,F,2,R,b\n");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "line 2: records must be sorted by last_step (2 after 4)\n");
  r = run("encode", "1,F,4,R,dark red\n");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  // The CSV reader holds every colour to the format's grammar, naming the line.
  EXPECT_EQ(r.err, "line 1: colour 'dark red' has byte 0x20 at 4 (only '!'..'~' except ',' are allowed)\n");
  r = run("pack", "1,R,\xff\xfe\n");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "line 1: colour has byte 0xff at 0 (only '!'..'~' except ',' are allowed)\n");
  r = run("encode --target 'a b'", "");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "target colour 'a b' has byte 0x20 at 1 (only '!'..'~' except ',' are allowed)\n");
  // The option parser knows --target takes a value: a missing one is named as such.
  r = run("encode --target", "");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "lm_route: --target needs a value\n(see lm_route --help)\n");
  r = run("plan --target red", "");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "lm_route: unknown option '--target' for plan\n(see lm_route --help)\n");
}

TEST(LmRouteCodec, WriteErrorsExitTwoWithAMessage)
{
  const std::string packed = kFixtures + "/routes/paper_example.packed.csv";
  const std::string err = lm_nav::test::processTempDir() + "lm_route_full.err";
  for (const std::string& args : {"encode '" + packed + "'", "decode '" + kCompact + "paper_example.lrt'"})
  {
    const std::string cmd = "'" + kExe + "' " + args + " > /dev/full 2> '" + err + "'";
    const int rc = std::system(cmd.c_str());
    EXPECT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 2) << args;
    EXPECT_EQ(slurp(err), "lm_route: write error on standard output: No space left on device\n") << args;
  }
}

TEST(LmRouteCodec, EncodeRefusesToWriteBinaryToATerminal)
{
  // script(1) gives the tool a terminal as its standard output; -e passes its exit status on.
  const std::string packed = kFixtures + "/routes/paper_example.packed.csv";
  const Result r =
      lm_nav::test::runTool("/usr/bin/script", "-qec \"'" + kExe + "' encode '" + packed + "'\" /dev/null");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("lm_route: refusing to write binary to a terminal"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("LR"), std::string::npos);
}

TEST(LmRouteCodec, WireStatsOfThePaperExample)
{
  const std::string raw = kFixtures + "/routes/paper_example.csv";
  const Result r = run("stats --wire '" + raw + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  // Raw CSV: the fixture's triple lines, without the comment and the header.
  std::istringstream in(slurp(raw));
  std::string line;
  size_t raw_bytes = 0;
  while (std::getline(in, line))
    raw_bytes += line.empty() || line[0] == '#' || line == lm_nav::lab::kRawHeader ? 0 : line.size() + 1;
  const Result packed = run("pack '" + raw + "'");
  const size_t compact = run("encode", packed.out).out.size();
  std::istringstream records(packed.out);
  const size_t message =
      lm_nav::core::packedRouteMessageBytes(lm_nav::core::PackedRoute(lm_nav::lab::readRecords(records)));
  char expected[512];
  std::snprintf(
      expected, sizeof(expected),
      "records: 4\nraw triples: 16\nscout steps: 9\nraw CSV: %zu bytes\nPackedRoute message: %zu bytes (%.1f a "
      "record)\ncompact: %zu bytes (%.1f a record)\ntrajectory replay: %d bytes\n",
      raw_bytes, message, message / 4.0, compact, compact / 4.0, 9 * 8);
  EXPECT_EQ(r.out, expected);
  const Result bad = run("stats --wire", "1,F,a\n1,FF,b\n");
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(bad.out, "");
  EXPECT_EQ(bad.err, "line 2: unknown direction 'FF' (expected R, FR, F, FL or L)\n");
}

TEST(LmRouteCodec, HelpDocumentsTheNewSubcommands)
{
  const Result r = run("--help");
  EXPECT_EQ(r.status, 0);
  for (const char* word : {"encode", "decode", "--target", "stats --wire", "doc/route_format.md", "bad CRC",
                           "truncated at byte N", "unknown version N", "bad magic", "100000 records", "4096 colours"})
    EXPECT_NE(r.out.find(word), std::string::npos) << word;
}
}  // namespace
