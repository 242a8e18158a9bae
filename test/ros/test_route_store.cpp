// Runs inside route_store.test against a live lm_route_store node.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include "lm_nav/GetRoute.h"
#include "lm_nav/PackedRoute.h"
#include "lm_nav/StoreRoute.h"
#include "lm_nav/ros/compact_route.h"
#include "lm_nav/ros/conversions.h"

namespace
{
lm_nav::PackedRoute route(const std::string& colour)
{
  using lm_nav::core::Direction;
  return lm_nav::toMsg(
      lm_nav::core::PackedRoute({{1, Direction::FR, 4, Direction::R, colour}, {2, Direction::F, 6, Direction::F, "b"}},
                                "food"),
      false, 12, 30);
}

bool latest(lm_nav::GetRoute& srv)
{
  srv.request.id = "";
  return ros::service::call("/get_route", srv) && srv.response.found;
}

TEST(RouteStore, RefusesAMalformedRouteAndKeepsServing)
{
  ros::NodeHandle nh;
  ASSERT_TRUE(ros::service::waitForService("/get_route", 20000));
  ros::Publisher pub = nh.advertise<lm_nav::PackedRoute>("/routes", 10, true);
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(20);
  while (pub.getNumSubscribers() == 0 && ros::WallTime::now() < end)
    ros::WallDuration(0.05).sleep();
  ASSERT_GT(pub.getNumSubscribers(), 0u);

  lm_nav::PackedRoute bad = route("a");
  bad.entries[1].last_dir = 9;
  pub.publish(bad);
  ros::WallDuration(0.5).sleep();
  const std::string marker = "marker_" + std::to_string(ros::WallTime::now().toNSec());
  pub.publish(route(marker));

  lm_nav::GetRoute srv;
  bool stored = false;
  while (!stored && ros::WallTime::now() < end)
  {
    stored = latest(srv) && srv.response.route.entries[0].colour == marker;
    ros::WallDuration(0.05).sleep();
  }
  ASSERT_TRUE(stored) << "the valid route after the malformed one was not stored";
  EXPECT_EQ(srv.response.route.entries.size(), 2u);
  EXPECT_EQ(srv.response.route.entries[1].last_dir, lm_nav::Landmark::F);
  EXPECT_FALSE(srv.response.route.reversed);
  const std::string id = srv.response.route.id;
  EXPECT_EQ(id.rfind("route_", 0), 0u);

  srv.request.id = id;
  srv.request.reversed = true;
  ASSERT_TRUE(ros::service::call("/get_route", srv));
  EXPECT_TRUE(srv.response.found);
  EXPECT_TRUE(srv.response.route.reversed);

  srv.request.id = "route_does_not_exist";
  ASSERT_TRUE(ros::service::call("/get_route", srv));
  EXPECT_FALSE(srv.response.found);
  EXPECT_EQ(srv.response.message, "no route 'route_does_not_exist'");
}

TEST(RouteStore, StoresACompactRouteAndKeepsServingAfterADamagedOne)
{
  ros::NodeHandle nh;
  ASSERT_TRUE(ros::service::waitForService("/get_route", 20000));
  ros::Publisher pub = nh.advertise<lm_nav::CompactRoute>("/routes_compact", 10, true);
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(20);
  while (pub.getNumSubscribers() == 0 && ros::WallTime::now() < end)
    ros::WallDuration(0.05).sleep();
  ASSERT_GT(pub.getNumSubscribers(), 0u);

  const std::string marker = "compact_" + std::to_string(ros::WallTime::now().toNSec());
  const lm_nav::core::PackedRoute sent = lm_nav::fromMsg(route(marker));
  lm_nav::CompactRoute bad = lm_nav::toCompactMsg(sent);
  bad.data.back() ^= 1;  // the CRC no longer matches
  pub.publish(bad);
  ros::WallDuration(0.5).sleep();
  pub.publish(lm_nav::toCompactMsg(sent));

  lm_nav::GetRoute srv;
  bool stored = false;
  while (!stored && ros::WallTime::now() < end)
  {
    stored = latest(srv) && srv.response.route.entries[0].colour == marker;
    ros::WallDuration(0.05).sleep();
  }
  ASSERT_TRUE(stored) << "the compact route was not stored";
  EXPECT_EQ(lm_nav::fromMsg(srv.response.route).records(), sent.records());
  EXPECT_EQ(srv.response.route.target_colour, "food");
}
TEST(RouteStore, StoreRouteAnswersOnDiskAndStoresOneRoutePerSourceId)
{
  ros::NodeHandle nh;  // keeps the node up for the service calls
  ASSERT_TRUE(ros::service::waitForService("/store_route", 20000));
  lm_nav::StoreRoute srv;
  srv.request.route = route("service");
  ASSERT_TRUE(ros::service::call("/store_route", srv));
  EXPECT_FALSE(srv.response.stored);
  EXPECT_EQ(srv.response.message, "route.id is empty: the store keeps one route per id");

  srv.request.route.id = "test/" + std::to_string(ros::WallTime::now().toNSec());
  ASSERT_TRUE(ros::service::call("/store_route", srv));
  ASSERT_TRUE(srv.response.stored) << srv.response.message;
  EXPECT_FALSE(srv.response.duplicate);
  const std::string id = srv.response.id;
  lm_nav::GetRoute get;
  get.request.id = id;
  ASSERT_TRUE(ros::service::call("/get_route", get));
  EXPECT_TRUE(get.response.found) << "acknowledged, so stored";

  ASSERT_TRUE(ros::service::call("/store_route", srv));
  EXPECT_TRUE(srv.response.stored);
  EXPECT_TRUE(srv.response.duplicate) << "a retried route is stored once";
  EXPECT_EQ(srv.response.id, id);

  srv.request.route.id += "/other";
  srv.request.route.entries[0].first_dir = 9;
  ASSERT_TRUE(ros::service::call("/store_route", srv));
  EXPECT_FALSE(srv.response.stored);
  EXPECT_EQ(srv.response.message.rfind("route rejected: ", 0), 0u) << srv.response.message;
}
}  // namespace

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "route_store_test");
  return RUN_ALL_TESTS();
}
