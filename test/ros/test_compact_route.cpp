// CompactRoute conversions: the route through the compact format and back, and damaged data.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "lm_nav/core/route_codec.h"
#include "lm_nav/ros/compact_route.h"
#include "lm_nav/ros/conversions.h"
#include "lm_nav_test/error_of.h"
#include "lm_nav_test/random_route.h"

namespace
{
using lm_nav::core::Direction;

TEST(CompactRoute, RouteRoundTripThroughTheMessage)
{
  for (uint64_t seed = 1; seed <= 200; ++seed)
  {
    lm_nav::core::PackedRoute route = lm_nav::test::randomRoute(seed);
    if (route.targetColour().empty())
      route = lm_nav::core::PackedRoute(route.records(), "food");
    lm_nav::CompactRoute msg = lm_nav::toCompactMsg(route);
    EXPECT_EQ(msg.data, lm_nav::core::encodeRoute(route));
    msg.header.seq = 3;
    msg.header.frame_id = "map";
    const lm_nav::core::PackedRoute back = lm_nav::fromMsg(msg);
    ASSERT_EQ(back.records(), route.records()) << "seed " << seed;
    EXPECT_EQ(back.targetColour(), route.targetColour());
    // As a PackedRoute message: the same route as toMsg() gives, under the compact message's header.
    const lm_nav::PackedRoute packed = lm_nav::packedMsgOf(msg);
    EXPECT_EQ(packed.header.frame_id, "map");
    EXPECT_EQ(packed.header.seq, 3u);
    EXPECT_FALSE(packed.reversed);
    EXPECT_EQ(lm_nav::fromMsg(packed).records(), route.records());
    EXPECT_EQ(lm_nav::planOf(packed, lm_nav::core::FollowerParams()).size(), route.size());
  }
}

TEST(CompactRoute, ARoutesIdIsItsFramesCrcAndDiffersBetweenRoutes)
{
  std::set<std::string> ids;
  for (uint64_t seed = 1; seed <= 200; ++seed)
  {
    lm_nav::core::PackedRoute route = lm_nav::test::randomRoute(seed);
    if (route.targetColour().empty())
      route = lm_nav::core::PackedRoute(route.records(), "food");
    const lm_nav::CompactRoute msg = lm_nav::toCompactMsg(route);
    const std::string id = lm_nav::contentId(msg);
    ASSERT_EQ(id.size(), 8u);
    // The frame's own CRC, least significant byte first.
    const size_t n = msg.data.size();
    const uint32_t stored = static_cast<uint32_t>(msg.data[n - 4]) | static_cast<uint32_t>(msg.data[n - 3]) << 8 |
                            static_cast<uint32_t>(msg.data[n - 2]) << 16 | static_cast<uint32_t>(msg.data[n - 1]) << 24;
    EXPECT_EQ(std::stoul(id, nullptr, 16), stored) << "seed " << seed;
    EXPECT_NE(id, "2144df1c") << "the CRC of a whole frame: the same for every route";
    ids.insert(id);
  }
  EXPECT_GT(ids.size(), 150u) << "random routes repeat, but not that often";
  lm_nav::CompactRoute bad;
  bad.data = {1, 2, 3};
  EXPECT_EQ(lm_nav::test::errorOf([&] { lm_nav::contentId(bad); }), "data: 3 bytes, too short for a frame and its CRC");
}

TEST(CompactRoute, DamagedDataAndRoutesTheFormatCannotCarryNameTheProblem)
{
  const lm_nav::core::PackedRoute route({{1, Direction::FR, 7, Direction::R, "green"}}, "food");
  lm_nav::CompactRoute msg = lm_nav::toCompactMsg(route);
  msg.data[2] = 9;
  EXPECT_EQ(lm_nav::test::errorOf<lm_nav::MessageError>([&] { lm_nav::fromMsg(msg); }),
            "data: unknown version 9 (this build reads version 1)");
  msg.data.clear();
  EXPECT_EQ(lm_nav::test::errorOf<lm_nav::MessageError>([&] { lm_nav::packedMsgOf(msg); }),
            "data: truncated at byte 0: the magic at byte 0 needs 1 more");
  const lm_nav::core::PackedRoute spaced({{1, Direction::FR, 7, Direction::R, "dark green"}}, "food");
  EXPECT_EQ(lm_nav::test::errorOf<lm_nav::MessageError>([&] { lm_nav::toCompactMsg(spaced); }),
            "route: record 0: colour 'dark green' has byte 0x20 at 4 (only '!'..'~' except ',' are allowed)");
}
}  // namespace
