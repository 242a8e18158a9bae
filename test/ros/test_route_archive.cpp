#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>

#include <rosbag/bag.h>

#include "../../src/lm_route_store/route_archive.h"
#include "lm_nav/ros/conversions.h"

namespace
{
using lm_nav::core::Direction;

std::string freshDir(const std::string& name)
{
  const std::string dir = ::testing::TempDir() + "lm_nav_archive_" + name + "_" + std::to_string(getpid());
  std::system(("rm -rf '" + dir + "'").c_str());
  return dir;
}

lm_nav::PackedRoute routeMsg(int n)
{
  std::vector<lm_nav::core::RouteRecord> recs;
  for (int i = 0; i < n; ++i)
    recs.push_back({i, Direction::FR, i + 2, i % 2 ? Direction::L : Direction::R, "lm_" + std::to_string(i)});
  return lm_nav::toMsg(lm_nav::core::PackedRoute(recs, "food"), false, static_cast<size_t>(n * 10), n * 20);
}

TEST(RouteArchive, StoresAndSurvivesARestart)
{
  const std::string dir = freshDir("restart");
  {
    lm_nav::RouteArchive a(dir + "/nested");
    EXPECT_EQ(a.size(), 0u);
    EXPECT_FALSE(a.get("").has_value());
    EXPECT_EQ(a.add(routeMsg(3)).id, "route_0001");
    EXPECT_EQ(a.add(routeMsg(5)).id, "route_0002");
    EXPECT_EQ(a.get("")->entries.size(), 5u) << "the latest";
  }
  // A new process (a restart, or after a crash): everything acknowledged is still there.
  lm_nav::RouteArchive b(dir + "/nested");
  EXPECT_EQ(b.size(), 2u);
  EXPECT_TRUE(b.problems().empty());
  ASSERT_TRUE(b.get("route_0001").has_value());
  EXPECT_EQ(b.get("route_0001")->entries.size(), 3u);
  EXPECT_EQ(b.get("route_0001")->scout_steps, 60u);
  EXPECT_EQ(b.get("")->id, "route_0002");
  EXPECT_EQ(lm_nav::fromMsg(*b.get("route_0002")).records(), lm_nav::fromMsg(routeMsg(5)).records());
  EXPECT_EQ(b.add(routeMsg(1)).id, "route_0003") << "ids go on after a restart";
  EXPECT_FALSE(b.get("route_9999").has_value());
}

TEST(RouteArchive, MalformedRouteIsRefusedAndNothingIsWritten)
{
  const std::string dir = freshDir("malformed");
  lm_nav::RouteArchive a(dir);
  lm_nav::PackedRoute bad = routeMsg(2);
  bad.entries[0].first_dir = 7;
  EXPECT_THROW(a.add(bad), lm_nav::MessageError);
  EXPECT_EQ(a.size(), 0u);
  EXPECT_EQ(lm_nav::RouteArchive(dir).size(), 0u);
  EXPECT_EQ(a.add(routeMsg(2)).id, "route_0001") << "the refused route took no id";
}

TEST(RouteArchive, HugeAndEmptyRoutes)
{
  const std::string dir = freshDir("huge");
  lm_nav::RouteArchive a(dir);
  a.add(routeMsg(0));
  a.add(routeMsg(20000));
  lm_nav::RouteArchive b(dir);
  EXPECT_EQ(b.get("route_0001")->entries.size(), 0u);
  EXPECT_EQ(b.get("route_0002")->entries.size(), 20000u);
}

TEST(RouteArchive, UnreadableFilesAreReportedAndLeftAlone)
{
  const std::string dir = freshDir("corrupt");
  {
    lm_nav::RouteArchive a(dir);
    a.add(routeMsg(2));
  }
  std::ofstream(dir + "/garbage.bag") << "not a bag";
  std::ofstream(dir + "/route_0002.bag.part") << "an interrupted write";
  lm_nav::RouteArchive b(dir);
  EXPECT_EQ(b.size(), 1u);
  ASSERT_EQ(b.problems().size(), 1u);
  EXPECT_NE(b.problems()[0].find("garbage.bag"), std::string::npos) << b.problems()[0];
  std::ifstream still(dir + "/garbage.bag");
  EXPECT_TRUE(still.good()) << "nothing but the interrupted write is deleted";
  ASSERT_EQ(b.recovery().size(), 1u);
  EXPECT_EQ(b.recovery()[0], dir + "/route_0002.bag.part: an interrupted write, removed (incomplete)");
  EXPECT_FALSE(std::ifstream(dir + "/route_0002.bag.part").good());
}

TEST(RouteArchive, AnUnreadableFileKeepsItsNumber)
{
  const std::string dir = freshDir("keeps_number");
  {
    lm_nav::RouteArchive a(dir);
  }
  std::ofstream(dir + "/route_0005.bag") << "written by something else";
  lm_nav::RouteArchive a(dir);
  EXPECT_EQ(a.problems().size(), 1u);
  EXPECT_EQ(a.add(routeMsg(1)).id, "route_0006") << "route_0005.bag is not written over";
  std::string kept;
  std::getline(std::ifstream(dir + "/route_0005.bag"), kept);
  EXPECT_EQ(kept, "written by something else");
}

TEST(RouteArchive, OneRoutePerSourceIdAcrossRestarts)
{
  const std::string dir = freshDir("idempotent");
  lm_nav::PackedRoute r = routeMsg(2);
  r.id = "/scout/scout_controller/seed_1/42/1";
  bool already = true;
  {
    lm_nav::RouteArchive a(dir);
    EXPECT_EQ(a.add(r, &already).id, r.id);
    EXPECT_FALSE(already);
    EXPECT_EQ(a.pathOf(r.id), dir + "/route_0001.bag");
    EXPECT_EQ(a.add(r, &already).id, r.id) << "a relatched or retried route";
    EXPECT_TRUE(already);
  }
  lm_nav::RouteArchive b(dir);
  EXPECT_EQ(b.add(r, &already).id, r.id) << "a restart still knows it";
  EXPECT_TRUE(already);
  EXPECT_EQ(b.size(), 1u);
  r.id.clear();
  EXPECT_EQ(b.add(r, &already).id, "route_0002") << "no id: the store gives one";
  EXPECT_FALSE(already);
}

TEST(RouteArchive, IdsHaveNoDigitLimit)
{
  const std::string dir = freshDir("digits");
  {
    lm_nav::RouteArchive a(dir);  // makes the directory
  }
  lm_nav::PackedRoute r = routeMsg(1);
  r.id = "route_9999";
  {
    rosbag::Bag bag(dir + "/route_9999.bag", rosbag::bagmode::Write);
    bag.write(lm_nav::RouteArchive::kTopic, ros::Time(1, 0), r);
  }
  {
    lm_nav::RouteArchive a(dir);
    EXPECT_EQ(a.add(routeMsg(2)).id, "route_10000");
  }
  // After a restart the five-digit id is known: the next one is new, nothing is overwritten.
  lm_nav::RouteArchive b(dir);
  EXPECT_EQ(b.size(), 2u);
  EXPECT_EQ(b.get("")->id, "route_10000");
  EXPECT_EQ(b.add(routeMsg(3)).id, "route_10001");
  EXPECT_EQ(lm_nav::RouteArchive(dir).get("route_10000")->entries.size(), 2u);
}

TEST(RouteArchive, AWholeInterruptedWriteIsCompletedAtStart)
{
  const std::string dir = freshDir("recover");
  {
    lm_nav::RouteArchive a(dir);
    a.add(routeMsg(2));
    a.add(routeMsg(3));
  }
  // A crash between the sync and the rename leaves a whole route under the temporary name.
  ASSERT_EQ(std::rename((dir + "/route_0002.bag").c_str(), (dir + "/route_0002.bag.part").c_str()), 0);
  lm_nav::RouteArchive b(dir);
  EXPECT_EQ(b.size(), 2u);
  ASSERT_EQ(b.recovery().size(), 1u);
  EXPECT_EQ(b.recovery()[0], dir + "/route_0002.bag.part: an interrupted write, completed as route_0002");
  EXPECT_EQ(b.get("")->id, "route_0002");
  EXPECT_EQ(b.add(routeMsg(1)).id, "route_0003");
  EXPECT_TRUE(lm_nav::RouteArchive(dir).recovery().empty());
}
}  // namespace
