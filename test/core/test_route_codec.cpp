#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "lm_nav/core/mission_run.h"
#include "lm_nav/core/route_codec.h"
#include "lm_nav/lab/generator.h"
#include "lm_nav/lab/route_io.h"
#include "lm_nav_test/error_of.h"
#include "lm_nav_test/random_route.h"

using lm_nav::core::decodeRoute;
using lm_nav::core::Direction;
using lm_nav::core::encodeRoute;
using lm_nav::core::PackedRoute;
using lm_nav::core::RouteCodecError;
using lm_nav::core::RouteRecord;
using lm_nav::test::errorOf;

namespace
{
using Bytes = std::vector<uint8_t>;

const Direction kDirs[] = {Direction::R, Direction::FR, Direction::F, Direction::FL, Direction::L};

std::string decodeError(const Bytes& b)
{
  return errorOf<RouteCodecError>([&] { decodeRoute(b); });
}

void expectRoundTrip(const PackedRoute& route)
{
  const PackedRoute back = decodeRoute(encodeRoute(route));
  EXPECT_EQ(back.records(), route.records());
  EXPECT_EQ(back.targetColour(), route.targetColour());
}

/// Bytes with a valid header, length and CRC around `body` (record count onwards), as a crafted
/// input would be: the checks behind the CRC must hold on their own.
Bytes seal(const Bytes& body)
{
  Bytes out = {'L', 'R', 1};
  const size_t length = 3 + 1 + body.size() + 4;
  EXPECT_LT(length, 128u);
  out.push_back(static_cast<uint8_t>(length));
  out.insert(out.end(), body.begin(), body.end());
  const uint32_t crc = lm_nav::core::crc32(out.data(), out.size());
  for (int k = 0; k < 4; ++k)
    out.push_back(static_cast<uint8_t>(crc >> (8 * k)));
  return out;
}

TEST(RouteCodec, Crc32IsTheStandardOne)
{
  const std::string check = "123456789";
  EXPECT_EQ(lm_nav::core::crc32(reinterpret_cast<const uint8_t*>(check.data()), check.size()), 0xcbf43926u);
  EXPECT_EQ(lm_nav::core::crc32(nullptr, 0), 0u);
  // Continuing from a partial CRC gives the CRC of the whole.
  const uint32_t part = lm_nav::core::crc32(reinterpret_cast<const uint8_t*>(check.data()), 4);
  EXPECT_EQ(lm_nav::core::crc32(reinterpret_cast<const uint8_t*>(check.data()) + 4, 5, part), 0xcbf43926u);
}

TEST(RouteCodec, LayoutIsAsDocumented)
{
  // The worked example of doc/route_format.md.
  const PackedRoute route({{2, Direction::FL, 3, Direction::L, "red"}, {1, Direction::FR, 300, Direction::R, "blue"}},
                          "food");
  const Bytes b = encodeRoute(route);
  const Bytes expected = {'L', 'R',  1,    34,                                          // magic, version, length
                          2,   2,    4,    'f',        'o',  'o',       'd',            // counts, target colour
                          3,   'r',  'e',  'd',        4,    'b',       'l', 'u', 'e',  // colour table
                          0,   3,    1,    3 | 4 << 3,                                  // red: 3 (+3), span 1, FL, L
                          1,   0xa9, 0x02, 0xab,       0x02, 1 | 0 << 3};               // blue: 300 (+297), span 299
  ASSERT_EQ(b.size(), 34u);
  EXPECT_EQ(Bytes(b.begin(), b.begin() + 30), expected);
  const uint32_t crc = lm_nav::core::crc32(b.data(), 30);
  EXPECT_EQ(Bytes(b.begin() + 30, b.end()), Bytes({static_cast<uint8_t>(crc), static_cast<uint8_t>(crc >> 8),
                                                   static_cast<uint8_t>(crc >> 16), static_cast<uint8_t>(crc >> 24)}));
}

TEST(RouteCodec, RoundTripOfThousandsOfSeededRoutes)
{
  size_t records = 0;
  for (uint64_t seed = 1; seed <= 3000; ++seed)
  {
    const PackedRoute route = lm_nav::test::randomRoute(seed);
    const Bytes b = encodeRoute(route);
    const PackedRoute back = decodeRoute(b);
    ASSERT_EQ(back.records(), route.records()) << "seed " << seed;
    ASSERT_EQ(back.targetColour(), route.targetColour()) << "seed " << seed;
    ASSERT_EQ(encodeRoute(back), b) << "seed " << seed;
    records += route.size();
  }
  EXPECT_GT(records, 100000u);  // the routes are not trivially small
}

TEST(RouteCodec, PackedCsvThroughTheCodecIsUnchanged)
{
  // What lm_route encode and decode do, without the processes: CSV -> binary -> CSV.
  for (uint64_t seed = 1; seed <= 2000; ++seed)
  {
    std::ostringstream csv;
    lm_nav::lab::writeRecords(csv, lm_nav::test::randomRoute(seed).records());
    std::istringstream in(csv.str());
    const PackedRoute back = decodeRoute(encodeRoute(PackedRoute(lm_nav::lab::readRecords(in))));
    std::ostringstream again;
    lm_nav::lab::writeRecords(again, back.records());
    ASSERT_EQ(again.str(), csv.str()) << "seed " << seed;
  }
}

TEST(RouteCodec, RoundTripOfSeededScoutRuns)
{
  size_t found = 0;
  for (uint64_t seed = 1; seed <= 40; ++seed)
  {
    lm_nav::lab::GeneratorParams gp;
    gp.obstacles = seed % 2 == 0;
    gp.layout = seed % 4 < 2 ? lm_nav::lab::LandmarkLayout::Regular : lm_nav::lab::LandmarkLayout::Irregular;
    lm_nav::core::Rng rng(seed);
    const lm_nav::core::World world = lm_nav::lab::generateWorld(gp, rng);
    const lm_nav::core::ScoutRun run = lm_nav::core::runScout(world, lm_nav::core::TrialParams(), seed);
    found += run.found;
    expectRoundTrip(run.packed);
    EXPECT_FALSE(run.packed.targetColour().empty());
  }
  EXPECT_GT(found, 20u);
}

TEST(RouteCodec, EmptyAndHugeRoutes)
{
  const Bytes empty = encodeRoute(PackedRoute());
  EXPECT_EQ(empty.size(), 3u + 1u + 3u + 4u);  // magic, version, length, two counts, no target, CRC
  expectRoundTrip(PackedRoute());
  expectRoundTrip(PackedRoute({}, "food"));

  std::vector<RouteRecord> records;
  for (int i = 0; i < 5000; ++i)
    records.push_back({3 * i, kDirs[i % 5], 3 * i + i % 4, kDirs[(i / 5) % 5], "lm_" + std::to_string(i % 97)});
  const PackedRoute huge(records, "food");
  const Bytes b = encodeRoute(huge);
  EXPECT_LE(b.size(), 4u * 5000 + 97 * 7 + 20);
  expectRoundTrip(huge);

  records.assign(lm_nav::core::kRouteMaxRecords, {1, Direction::F, 1, Direction::F, "a"});
  expectRoundTrip(PackedRoute(records, "food"));
}

TEST(RouteCodec, ALongRouteFitsInUnder500Bytes)
{
  // 70 records over 25 landmarks, steps a few apart: a typical long scout route.
  std::vector<RouteRecord> records;
  for (int i = 0; i < 70; ++i)
    records.push_back({5 * i, kDirs[i % 5], 5 * i + 3, kDirs[(i + 2) % 5], lm_nav::lab::landmarkColourName(i % 25)});
  const Bytes b = encodeRoute(PackedRoute(records, "food"));
  const size_t table = 25 * 6;  // "lm_NN" and its length
  EXPECT_LE(b.size(), 4 * 70 + table + 16);
  EXPECT_LT(b.size(), 500u);
}

TEST(RouteCodec, RefusesWhatTheFormatCannotCarry)
{
  auto encodeError = [](const PackedRoute& r) { return errorOf<RouteCodecError>([&] { encodeRoute(r); }); };
  std::vector<RouteRecord> many(lm_nav::core::kRouteMaxRecords + 1, {1, Direction::F, 1, Direction::F, "a"});
  EXPECT_EQ(encodeError(PackedRoute(many)), "too many records: 100001 (the limit is 100000)");
  std::vector<RouteRecord> colourful;
  for (int i = 0; i <= 4096; ++i)
    colourful.push_back({i, Direction::F, i, Direction::F, "c" + std::to_string(i)});
  EXPECT_EQ(encodeError(PackedRoute(colourful)), "too many colours: 4097 (the limit is 4096)");
  colourful.pop_back();
  expectRoundTrip(PackedRoute(colourful));
  EXPECT_EQ(encodeError(PackedRoute({{1, Direction::F, 2, Direction::R, std::string(256, 'a')}})),
            "record 0: colour '" + std::string(256, 'a') + "' has 256 bytes (the limit is 255)");
  expectRoundTrip(PackedRoute({{1, Direction::F, 2, Direction::R, std::string(255, 'a')}}, std::string(255, 'b')));
  EXPECT_EQ(encodeError(PackedRoute({{1, Direction::F, 2, Direction::R, "dark red"}})),
            "record 0: colour 'dark red' has byte 0x20 at 4 (only '!'..'~' except ',' are allowed)");
  EXPECT_EQ(encodeError(PackedRoute({{1, Direction::F, 2, Direction::R, "a,b"}})),
            "record 0: colour 'a,b' has byte 0x2c at 1 (only '!'..'~' except ',' are allowed)");
  EXPECT_EQ(encodeError(PackedRoute({{1, Direction::F, 2, Direction::R, ""}})), "record 0: colour '' is empty");
  EXPECT_EQ(encodeError(PackedRoute({}, "a\nb")),
            "target colour 'a\nb' has byte 0x0a at 1 (only '!'..'~' except ',' are allowed)");
  EXPECT_EQ(encodeError(PackedRoute({{-1, Direction::F, 2, Direction::R, "a"}})),
            "record 0: first_step -1 is negative");
  EXPECT_EQ(
      encodeError(PackedRoute({{0, Direction::F, 0, Direction::R, "a"}, {5, Direction::F, 2, Direction::R, "b"}})),
      "record 1: last_step 2 is before first_step 5");
  expectRoundTrip(PackedRoute({{0, Direction::F, 2147483647, Direction::R, "a"}}));
}

TEST(RouteCodec, RefusesDamagedBytesSayingWhatIsWrong)
{
  const PackedRoute route({{2, Direction::FL, 3, Direction::L, "red"}, {1, Direction::FR, 300, Direction::R, "blue"}},
                          "food");
  const Bytes good = encodeRoute(route);
  EXPECT_EQ(decodeError({}), "truncated at byte 0: the magic at byte 0 needs 1 more");
  Bytes b = good;
  b[1] = 'X';
  EXPECT_EQ(decodeError(b), "bad magic 0x4c 0x58 (expected 0x4c 0x52, \"LR\")");
  b = good;
  b[2] = 7;
  EXPECT_EQ(decodeError(b), "unknown version 7 (this build reads version 1)");
  b.assign(good.begin(), good.end() - 5);
  EXPECT_EQ(decodeError(b), "truncated at byte 29: the header declares 34 bytes");
  b = good;
  b.push_back(0);
  EXPECT_EQ(decodeError(b), "1 bytes after the end of the route at byte 34");
  b = good;
  b[12] ^= 0x01;
  char crc_message[64];
  std::snprintf(crc_message, sizeof(crc_message), "bad CRC: stored 0x%02x%02x%02x%02x, computed 0x%08x", b[33], b[32],
                b[31], b[30], lm_nav::core::crc32(b.data(), 30));
  EXPECT_EQ(decodeError(b), crc_message);

  // Every prefix and every single-bit flip is refused.
  for (size_t n = 0; n < good.size(); ++n)
    EXPECT_NE(decodeError(Bytes(good.begin(), good.begin() + n)), "") << n;
  for (size_t i = 0; i < good.size() * 8; ++i)
  {
    b = good;
    b[i / 8] ^= static_cast<uint8_t>(1u << (i % 8));
    EXPECT_NE(decodeError(b), "") << "bit " << i;
  }
}

TEST(RouteCodec, ChecksBehindTheCrcHoldOnTheirOwn)
{
  // Bodies: record count, colour count, target colour, colour table, records.
  EXPECT_EQ(decodeError(seal({0, 0, 0})), "");
  EXPECT_EQ(decodeError(seal({0xa1, 0x8d, 0x06, 0, 0})), "too many records: 100001 (the limit is 100000)");
  EXPECT_EQ(decodeError(seal({1, 0x81, 0x20, 0})), "too many colours: 4097 (the limit is 4096)");
  EXPECT_EQ(decodeError(seal({1, 2, 0})), "2 colours for 1 records");
  EXPECT_EQ(decodeError(seal({0x64, 1, 0, 1, 'a', 0, 1, 0, 0})),
            "100 records and 1 colours need more than the 6 bytes left at byte 7");
  EXPECT_EQ(decodeError(seal({1, 1, 0, 1, 'a', 1, 1, 0, 0})),
            "record 0 at byte 9: colour index 1 is outside the colour table of 1");
  EXPECT_EQ(decodeError(seal({1, 1, 0, 1, 'a', 0, 1, 2, 0})), "record 0 at byte 9: span 2 is longer than last_step 1");
  EXPECT_EQ(decodeError(seal({1, 1, 0, 1, 'a', 0, 1, 0, 5})), "record 0 at byte 9: bad direction byte 0x05");
  EXPECT_EQ(decodeError(seal({1, 1, 0, 1, 'a', 0, 1, 0, 0x40})), "record 0 at byte 9: bad direction byte 0x40");
  EXPECT_EQ(decodeError(seal({1, 1, 0, 1, 'a', 0, 0x81, 0, 0, 0})), "over-long step delta at byte 10");
  EXPECT_EQ(decodeError(seal({1, 1, 0, 1, 'a', 0, 0xff, 0xff, 0xff, 0xff, 0x0f, 0, 0})),
            "record 0 at byte 9: last_step 4294967295 is over the limit 2147483647");
  EXPECT_EQ(decodeError(seal({1, 1, 0, 1, 'a', 0, 0xff, 0xff, 0xff, 0xff, 0x1f, 0, 0})),
            "step delta at byte 10 is over 32 bits");
  EXPECT_EQ(decodeError(seal({1, 1, 0, 1, 'a', 0, 0xff, 0xff, 0xff, 0xff, 0xff, 0, 0})),
            "step delta at byte 10 is longer than 5 bytes");
  EXPECT_EQ(decodeError(seal({2, 2, 0, 1, 'a', 1, 'a', 0, 1, 0, 0, 1, 1, 0, 0})), "colour 1 'a' is colour 0 again");
  EXPECT_EQ(decodeError(seal({1, 1, 0, 1, ',', 0, 1, 0, 0})),
            "colour 0 at byte 7 has byte 0x2c at 0 (only '!'..'~' except ',' are allowed)");
  EXPECT_EQ(decodeError(seal({1, 1, 0, 0, 0, 1, 0, 0, 0})), "colour 0 at byte 7 is empty");
  EXPECT_EQ(decodeError(seal({0, 0, 1, ' '})),
            "target colour has byte 0x20 at 0 (only '!'..'~' except ',' are allowed)");
  EXPECT_EQ(decodeError(seal({0, 0, 0, 9})), "1 bytes left over after the records at byte 7");
  EXPECT_EQ(decodeError(seal({0, 0, 5, 'a'})), "truncated at byte 8: the target colour at byte 7 needs 5 more");
  EXPECT_EQ(decodeError({'L', 'R', 1, 6, 0, 0}), "length 6 is shorter than the header and the CRC");
  EXPECT_EQ(decodeError({'L', 'R', 1, 0x81, 0x80, 0x80, 0x08}), "length 16777217 is over the limit of 16777216 bytes");
}
TEST(RouteCodec, TheFuzzCorpusDecodesOrIsRefused)
{
  // The fuzzer's seeds and any input that once crashed it (kept there as regressions): each either
  // decodes to a route that encodes back to the same bytes, or is refused.
  size_t files = 0, routes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(LM_NAV_FUZZ_CORPUS))
  {
    std::ifstream in(entry.path(), std::ios::binary);
    const Bytes b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ++files;
    PackedRoute route;
    try
    {
      route = decodeRoute(b);
    }
    catch (const RouteCodecError&)
    {
      continue;
    }
    ++routes;
    EXPECT_EQ(encodeRoute(route), b) << entry.path();
  }
  EXPECT_GE(files, 5u);
  EXPECT_GE(routes, 4u);
}
}  // namespace
