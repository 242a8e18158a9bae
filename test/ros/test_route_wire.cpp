// The core's count of a PackedRoute message's bytes against ROS's own serialisation.
#include <gtest/gtest.h>
#include <ros/serialization.h>

#include "lm_nav/core/route_codec.h"
#include "lm_nav/ros/conversions.h"
#include "lm_nav_test/random_route.h"

namespace
{
TEST(RouteWire, PackedRouteMessageBytesAreWhatRosSerialises)
{
  for (uint64_t seed = 1; seed <= 300; ++seed)
  {
    const lm_nav::core::PackedRoute route = lm_nav::test::randomRoute(seed);
    lm_nav::PackedRoute msg = lm_nav::toMsg(route, seed % 2 == 0, 10 * seed, static_cast<int>(seed));
    ASSERT_EQ(lm_nav::core::packedRouteMessageBytes(route), ros::serialization::serializationLength(msg))
        << "seed " << seed;
    msg.header.frame_id = "map";
    msg.id = "route_0007";
    ASSERT_EQ(lm_nav::core::packedRouteMessageBytes(route, "map", "route_0007"),
              ros::serialization::serializationLength(msg));
  }
  EXPECT_EQ(lm_nav::core::packedRouteMessageBytes(lm_nav::core::PackedRoute()),
            ros::serialization::serializationLength(lm_nav::toMsg(lm_nav::core::PackedRoute(), false, 0, 0)));
}

TEST(RouteWire, WireCostOfAScoutSizedRoute)
{
  const lm_nav::core::PackedRoute route = lm_nav::test::randomRoute(11, 200, 25, 0.02);
  ASSERT_GT(route.size(), 20u);
  const lm_nav::core::WireCost w = lm_nav::core::wireCost(route, 900, 250);
  EXPECT_EQ(w.records, route.size());
  EXPECT_EQ(w.packed_message, ros::serialization::serializationLength(lm_nav::toMsg(route, false, 900, 250)));
  EXPECT_EQ(w.compact, lm_nav::core::encodeRoute(route).size());
  EXPECT_EQ(w.trajectory, 250u * 8u);
  EXPECT_LT(w.compact * 3, w.packed_message);
}
}  // namespace
