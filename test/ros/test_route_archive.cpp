#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>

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
  EXPECT_TRUE(still.good()) << "nothing is deleted";
}
}  // namespace
