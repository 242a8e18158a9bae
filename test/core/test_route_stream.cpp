// The streaming packer gives PackedRoute's records, in its order, while holding only the open
// sightings; lm_route pack streams through it.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "lm_nav/core/rng.h"
#include "lm_nav/core/route.h"
#include "lm_nav/lab/route_io.h"
#include "lm_nav_test/error_of.h"
#include "lm_nav_test/run_tool.h"

using lm_nav::core::Direction;
using lm_nav::core::RawTriple;
using lm_nav::core::RouteRecord;

namespace
{
/// A route where `colours` landmarks drift in and out of view, steps advance by 0 to `max_gap`,
/// and a colour may repeat within a step (colour confusion).
std::vector<RawTriple> randomRoute(uint64_t seed, size_t triples, int colours, int max_gap)
{
  lm_nav::core::Rng rng(seed);
  std::vector<RawTriple> raw;
  int step = rng.uniformInt(0, 3);
  while (raw.size() < triples)
  {
    step += rng.uniformInt(0, max_gap);
    const int seen = rng.uniformInt(1, 4);
    for (int k = 0; k < seen && raw.size() < triples; ++k)
      raw.push_back(RawTriple{step, static_cast<Direction>(rng.uniformInt(0, 4)),
                              "c" + std::to_string(rng.uniformInt(0, colours - 1)), 0.0});
  }
  return raw;
}

std::vector<RouteRecord> streamed(const std::vector<RawTriple>& raw)
{
  std::vector<RouteRecord> out;
  lm_nav::core::StreamingRoutePacker packer([&out](const RouteRecord& r) { out.push_back(r); });
  for (const RawTriple& t : raw)
    packer.add(t);
  packer.finish();
  return out;
}

TEST(StreamingPacker, SameRecordsInTheSameOrderAsPackedRoute)
{
  for (uint64_t seed = 1; seed <= 40; ++seed)
  {
    for (int max_gap : {1, 2, 5})
    {
      const std::vector<RawTriple> raw = randomRoute(seed, 2000, 2 + static_cast<int>(seed % 9), max_gap);
      const std::vector<RouteRecord> expected = lm_nav::core::pack(raw).records();
      ASSERT_EQ(streamed(raw), expected) << "seed " << seed << " max_gap " << max_gap;
    }
  }
}

TEST(StreamingPacker, EmptySingleAndTies)
{
  EXPECT_TRUE(streamed({}).empty());
  const std::vector<RouteRecord> one = streamed({RawTriple{7, Direction::L, "x", 0.0}});
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0], (RouteRecord{7, Direction::L, 7, Direction::L, "x"}));
  // b and a both end at step 2: recording order (b first) breaks the tie; c ends later.
  const std::vector<RouteRecord> ties = streamed({{1, Direction::F, "b", 0.0},
                                                  {2, Direction::F, "a", 0.0},
                                                  {2, Direction::R, "b", 0.0},
                                                  {2, Direction::R, "c", 0.0},
                                                  {3, Direction::L, "c", 0.0}});
  ASSERT_EQ(ties.size(), 3u);
  EXPECT_EQ(ties[0], (RouteRecord{1, Direction::F, 2, Direction::R, "b"}));
  EXPECT_EQ(ties[1], (RouteRecord{2, Direction::F, 2, Direction::F, "a"}));
  EXPECT_EQ(ties[2], (RouteRecord{2, Direction::R, 3, Direction::L, "c"}));
}

TEST(StreamingPacker, EmitsARecordOnceAStepPassesWithoutIt)
{
  std::vector<RouteRecord> out;
  lm_nav::core::StreamingRoutePacker packer([&out](const RouteRecord& r) { out.push_back(r); });
  packer.add(1, Direction::F, "a");
  packer.add(2, Direction::F, "b");
  EXPECT_TRUE(out.empty());  // a may still be seen at step 2
  packer.add(3, Direction::F, "b");
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].colour, "a");
  packer.add(9, Direction::F, "a");  // a gap: b is finished, a starts a new sighting
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[1], (RouteRecord{2, Direction::F, 3, Direction::F, "b"}));
  EXPECT_EQ(packer.openCount(), 1u);
  EXPECT_EQ(lm_nav::test::errorOf([&] { packer.add(8, Direction::F, "a"); }), "step 8 comes after step 9");
  packer.finish();
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(packer.recordCount(), 3u);
  EXPECT_EQ(packer.rawCount(), 4u);
  EXPECT_EQ(packer.openCount(), 0u);
}

TEST(StreamingPacker, HugeRouteHoldsOnlyTheColoursInView)
{
  // 10^6 triples over 10 landmarks that come and go: never more open sightings than colours, and
  // records leave as the route goes on.
  size_t emitted = 0;
  int last = -1;
  lm_nav::core::StreamingRoutePacker packer(
      [&](const RouteRecord& r)
      {
        EXPECT_GE(r.last_step, last);
        last = r.last_step;
        ++emitted;
      });
  size_t most_open = 0;
  for (int s = 0; s < 100000; ++s)
  {
    for (int k = 0; k < 10; ++k)
    {
      if ((s / (k + 5)) % 2 == 0)
        packer.add(s, Direction::F, "lm" + std::to_string(k));
    }
    most_open = std::max(most_open, packer.openCount());
  }
  EXPECT_LE(most_open, 10u);
  EXPECT_GT(emitted, packer.recordCount() - 11);
  packer.finish();
  EXPECT_EQ(emitted, packer.recordCount());
}

TEST(RouteText, LinesAcrossReadBlocksCrlfAndNoFinalNewline)
{
  // About 300 KB: lines are cut by the reader's 64 KB blocks; CRLF endings; the last line has no
  // newline; an error past the first block names its line.
  std::string text = "step,direction,colour\r\n";
  const int lines = 20000;
  for (int i = 0; i < lines; ++i)
    text += std::to_string(i) + " , FL , landmark_with_a_long_name_" + std::to_string(i % 7) + "\r\n";
  text += "20000,R,last";
  std::istringstream in(text);
  const std::vector<RawTriple> raw = lm_nav::lab::readRawTriples(in);
  ASSERT_EQ(raw.size(), static_cast<size_t>(lines) + 1);
  EXPECT_EQ(raw[12345].step, 12345);
  EXPECT_EQ(raw[12345].dir, Direction::FL);
  EXPECT_EQ(raw[12345].colour, "landmark_with_a_long_name_4");
  EXPECT_EQ(raw.back().colour, "last");
  std::istringstream bad(text.substr(0, text.size() - 13) + "\n5,F,x\n");
  EXPECT_EQ(lm_nav::test::errorOf([&] { lm_nav::lab::readRawTriples(bad); }),
            "line 20002: step 5 comes after step 19999 (steps must not go backwards)");
}

TEST(LmRoutePack, StreamsTheSameOutputAsTheWholeRoutePacked)
{
  const std::vector<RawTriple> raw = randomRoute(77, 50000, 12, 3);
  std::ostringstream in;
  in << lm_nav::lab::kRawHeader << "\n";
  for (const RawTriple& t : raw)
    in << t.step << "," << lm_nav::core::toString(t.dir) << "," << t.colour << "\n";
  std::ostringstream expected;
  lm_nav::lab::writeRecords(expected, lm_nav::core::pack(raw).records());
  const lm_nav::test::ToolResult r = lm_nav::test::runTool(LM_ROUTE_EXE, "pack", in.str());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, expected.str());
  // Bad input late in a long route: nothing on standard output.
  const lm_nav::test::ToolResult bad = lm_nav::test::runTool(LM_ROUTE_EXE, "pack", in.str() + "1,F,late\n");
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(bad.out, "");
  EXPECT_EQ(bad.err, "line 50002: step 1 comes after step " + std::to_string(raw.back().step) +
                         " (steps must not go backwards)\n");
}

TEST(StreamingPacker, ThousandsOfColoursGrowAndForgetTheirTable)
{
  // Far more colours than the packer keeps once their sightings end: the colour table grows,
  // forgets closed colours and reuses their slots, and the records stay PackedRoute's.
  for (int colours : {1500, 6000})
  {
    const std::vector<RawTriple> raw = randomRoute(5, 60000, colours, 2);
    ASSERT_EQ(streamed(raw), lm_nav::core::pack(raw).records()) << colours << " colours";
  }
}

/// The triples read from `text`, or its error.
std::string readOutcome(const std::string& text)
{
  std::istringstream in(text);
  std::string out;
  try
  {
    for (const RawTriple& t : lm_nav::lab::readRawTriples(in))
      out += std::to_string(t.step) + "|" + lm_nav::core::toString(t.dir) + "|" + t.colour + "\n";
  }
  catch (const std::exception& e)
  {
    out = std::string("error: ") + e.what();
  }
  return out;
}

TEST(RouteText, EveryLineReadsAfterAPlainLineAsItReadsFirst)
{
  // Lines after the first content line take a quicker way when they are plain: each of these,
  // good or bad, reads (or is refused) after a plain line exactly as on its own.
  const char* lines[] = {
      "1,R,lm_07",
      " 1 , FR , a ",
      "1,F,a\r",
      "1\t,L,a",
      "1,F,a b",
      "1,F, a",
      "9,F ,a",
      "9, F,a",
      "9,F,a ",
      "1,F,a,",
      "1,,a",
      "1,F,",
      "1,FX,a",
      "1,X,a",
      "1,RR,a",
      "1,LF,a",
      "1,fr,a",
      "1,F,a,b",
      "1,F",
      "1",
      "0001,L,lm",
      "123456789,R,x",
      "1234567890,R,x",
      "99999999999,F,a",
      "+5,F,a",
      "5x,F,a",
      "-3,F,a",
      "# c",
      "",
      "   ",
      "1,F,a#b",
      ",F,a",
      "2,FL,c,",
      "7,L,\xc3\xa9t\xc3\xa9",
      "3,FR,x\ty",
      "4,F,,",
      "5,,",
      ",,",
      "6,F,a,,",
  };
  size_t refused = 0;
  for (const char* line : lines)
  {
    const std::string alone = readOutcome(std::string(line) + "\n");
    const std::string after = readOutcome("0,F,first\n" + std::string(line) + "\n");
    if (alone.rfind("error: line 1: ", 0) == 0)
    {
      EXPECT_EQ(after, "error: line 2: " + alone.substr(15)) << "'" << line << "'";
      ++refused;
    }
    else
    {
      EXPECT_EQ(after, "0|F|first\n" + alone) << "'" << line << "'";
    }
  }
  EXPECT_GT(refused, 15u);
}

}  // namespace
