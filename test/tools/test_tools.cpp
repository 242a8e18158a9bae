// lm_trial, lm_world and lm_experiment run as a user runs them: arguments, files, exit status.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "lm_nav_test/run_tool.h"

namespace
{
const std::string kBin = LM_NAV_BIN_DIR;
const std::string kConfig = LM_NAV_CONFIG_DIR;
const std::string kFixtures = LM_NAV_TEST_FIXTURES;

using lm_nav::test::slurp;
using Result = lm_nav::test::ToolResult;

Result run(const std::string& tool, const std::string& args)
{
  return lm_nav::test::runTool(kBin + "/" + tool, args);
}

long fileSize(const std::string& path)
{
  struct stat st;
  return stat(path.c_str(), &st) == 0 ? static_cast<long>(st.st_size) : -1;
}

/// Each trace row's pose is where that tick was observed: a turn keeps the position and changes
/// the heading by 45 degrees, a step forward or back keeps the heading and moves at most one cell
/// each way (not at all when blocked); the scout starts at home.
void expectPosesFollowActions(const std::string& trace)
{
  std::stringstream in(trace);
  std::string line;
  std::getline(in, line);
  struct Row
  {
    std::string robot, action;
    double x = 0, y = 0, h = 0;
  };
  std::vector<Row> rows;
  while (std::getline(in, line))
  {
    std::vector<std::string> f;
    std::stringstream fields(line);
    for (std::string v; std::getline(fields, v, ',');)
      f.push_back(v);
    ASSERT_EQ(f.size(), 9u) << line;
    rows.push_back(Row{f[0], f[4], std::stod(f[6]), std::stod(f[7]), std::stod(f[8])});
  }
  ASSERT_GT(rows.size(), 10u);
  EXPECT_EQ(rows[0].x, 8.5) << "the default world's home cell (8, 10)";
  EXPECT_EQ(rows[0].y, 10.5);
  EXPECT_EQ(rows[0].h, 90.0);
  int turns = 0, moves = 0;
  for (size_t i = 1; i < rows.size(); ++i)
  {
    const Row& a = rows[i - 1];
    const Row& b = rows[i];
    if (a.robot != b.robot)
      continue;
    const double dh = std::fmod(b.h - a.h + 360.0, 360.0);
    if (a.action == "goleft" || a.action == "goright")
    {
      EXPECT_TRUE(b.x == a.x && b.y == a.y) << a.robot << " row " << i;
      EXPECT_EQ(dh, a.action == "goleft" ? 45.0 : 315.0) << a.robot << " row " << i;
      ++turns;
    }
    else if (a.action == "gofwd" || a.action == "goback")
    {
      EXPECT_EQ(dh, 0.0) << a.robot << " row " << i;
      EXPECT_LE(std::fabs(b.x - a.x), 1.001) << a.robot << " row " << i;  // printed to 3 decimals
      EXPECT_LE(std::fabs(b.y - a.y), 1.001) << a.robot << " row " << i;
      moves += b.x != a.x || b.y != a.y;
    }
  }
  EXPECT_GT(turns, 0);
  EXPECT_GT(moves, 0);
}

TEST(LmTrial, RunsOneTrialAndWritesCsvAndPng)
{
  const std::string dir = lm_nav::test::processTempDir();
  const std::string csv = dir + "trial.csv", png = dir + "trial.png", trace = dir + "trace.csv";
  std::remove(png.c_str());
  const Result r = run("lm_trial", "--world '" + kConfig + "/worlds/default.yaml' --seed 1 --csv '" + csv +
                                       "' --png '" + png + "' --trace '" + trace + "'");
  ASSERT_TRUE(r.status == 0 || r.status == 1) << r.err;
  EXPECT_NE(r.out.find("scout: "), std::string::npos);
  const std::string text = slurp(csv);
  for (const char* col : {"seed", "scout_found", "scout_steps", "raw_points", "packed_points", "follower_steps",
                          "success", "route_class"})
    EXPECT_NE(text.substr(0, text.find('\n')).find(col), std::string::npos) << col;
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 2);
  EXPECT_GT(fileSize(png), 1000);
  const std::string trace_text = slurp(trace);
  EXPECT_EQ(trace_text.rfind("robot,tick,automaton,state,action,current_point,x,y,heading_deg\nscout,1,", 0), 0u);
  expectPosesFollowActions(trace_text);
  // Same seed, same figures.
  const Result again = run("lm_trial", "--world '" + kConfig + "/worlds/default.yaml' --seed 1");
  EXPECT_EQ(again.out, r.out);
}

TEST(LmTrial, GeneratedWorld)
{
  const Result r = run("lm_trial", "--generate obstacles=yes,landmarks=irregular,topology=bounded --seed 4");
  ASSERT_TRUE(r.status == 0 || r.status == 1) << r.err;
  EXPECT_NE(r.out.find("generated (obstacles=yes,landmarks=irregular,topology=bounded)"), std::string::npos);
}

struct BadArgs
{
  const char* args;
  const char* message;
};

class LmTrialBadArgs : public ::testing::TestWithParam<BadArgs>
{
};

TEST_P(LmTrialBadArgs, ExitTwoAndNameTheArgument)
{
  const Result r = run("lm_trial", GetParam().args);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(GetParam().message), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
}

INSTANTIATE_TEST_SUITE_P(
    Cases, LmTrialBadArgs,
    ::testing::Values(BadArgs{"--seed 1", "give exactly one of --world FILE and --generate SPEC"},
                      BadArgs{"--world a.yaml --generate obstacles=yes", "give exactly one of"},
                      BadArgs{"--generate obstacles=yes --seed abc", "--seed 'abc': expected a non-negative integer"},
                      BadArgs{"--generate obstacles=perhaps", "--generate: parameter 'obstacles' = 'perhaps'"},
                      BadArgs{"--generate obstacles=yes --params cut=left", "--params: parameter 'cut' = 'left'"},
                      BadArgs{"--generate obstacles=yes --colour red", "unknown option '--colour'"},
                      BadArgs{"--generate obstacles=yes --png", "--png needs a value"},
                      BadArgs{"--world /nonexistent.yaml", "/nonexistent.yaml: cannot open the file"}));

TEST(LmWorld, ShowsAndRefusesWorldFiles)
{
  Result r = run("lm_world", "show '" + kConfig + "/worlds/default.yaml'");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("coverage: 0 free cells see no landmark"), std::string::npos);
  r = run("lm_world", "show '" + kFixtures + "/worlds/invalid/duplicate_colour.yaml'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("duplicate_colour.yaml: field 'landmarks[1].colour': duplicate colour 'red'"), std::string::npos)
      << r.err;
  r = run("lm_world", "generate --spec obstacle_density=2");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("parameter 'obstacle_density' = 2: must be in [0, 1]"), std::string::npos) << r.err;
  const std::string out = lm_nav::test::processTempDir() + "gen.yaml";
  r = run("lm_world", "generate --seed 9 --spec landmarks=irregular --out '" + out + "'");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(run("lm_world", "show '" + out + "'").status, 0);
}

TEST(LmExperiment, SmallBatchWritesTheTable)
{
  const std::string dir = lm_nav::test::processTempDir() + "lm_experiment_test";
  const Result r = run("lm_experiment", "--trials 3 --jobs 2 --quiet --out '" + dir + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("obstacles=yes,landmarks=irregular"), std::string::npos);
  EXPECT_NE(r.out.find("by route class (Table 3)"), std::string::npos);
  const std::string trials = slurp(dir + "/trials.csv");
  EXPECT_EQ(std::count(trials.begin(), trials.end(), '\n'), 1 + 4 * 3);
  EXPECT_EQ(slurp(dir + "/table3.csv").rfind("obstacles,landmarks,route_class,follower,trials,", 0), 0u);
  EXPECT_NE(slurp(dir + "/report.md").find("## Table 3, per cell"), std::string::npos);
  EXPECT_NE(r.out.find("where the route follower searched"), std::string::npos);
  EXPECT_NE(slurp(dir + "/report.md").find("## Where the route follower searched"), std::string::npos);
  // Without the route follower there is no search of a route to split.
  const Result none =
      run("lm_experiment", "--trials 1 --quiet --followers none --kinds 'obstacles=no,landmarks=regular'");
  ASSERT_EQ(none.status, 0) << none.err;
  EXPECT_EQ(none.out.find("where the route follower searched"), std::string::npos) << none.out;
  // The number of worker threads does not change a figure.
  const Result one = run("lm_experiment", "--trials 3 --jobs 1 --quiet");
  EXPECT_EQ(one.out.substr(0, one.out.find("\nwritten")), r.out.substr(0, r.out.find("\nwritten")));
  EXPECT_EQ(run("lm_experiment", "--trials 0").status, 2);
  EXPECT_EQ(run("lm_experiment", "--topology sphere").status, 2);
}

TEST(LmExperiment, BaselinesSweepsAndDeviationsOnTheSameSeeds)
{
  const std::string dir = lm_nav::test::processTempDir() + "lm_experiment_studies";
  const Result r = run("lm_experiment",
                       "--trials 4 --jobs 2 --quiet --kinds 'obstacles=no,landmarks=regular' "
                       "--followers route,none,replay --deviations --sweep 'slip=0,0.2' "
                       "--sweep-trials 2 --out '" +
                           dir + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("followers on the same worlds"), std::string::npos);
  EXPECT_NE(r.out.find("lost % off route % blind %\n"), std::string::npos) << r.out;
  // Replay without slip repeats the scout's path cell for cell: never off it, and exactly as blind
  // to the route's landmarks as the scout was.
  for (const std::string kind : {"obstacles=no,landmarks=regular", "all"})
  {
    const auto row = [&](const std::string& who)
    {
      const size_t at = r.out.find("\n" + kind + std::string(34 - kind.size(), ' ') + " " + who + " ");
      EXPECT_NE(at, std::string::npos) << kind << " " << who << "\n" << r.out;
      return at == std::string::npos ? std::string(20, ' ') : r.out.substr(at + 1, r.out.find('\n', at + 1) - at - 1);
    };
    const std::string replay = row("replay"), scout = row("scout");
    EXPECT_EQ(replay.substr(replay.size() - 20, 12), "         0.0") << replay;
    EXPECT_EQ(replay.substr(replay.size() - 8), scout.substr(scout.size() - 8)) << replay << "\n" << scout;
    EXPECT_NE(scout.substr(scout.size() - 8), "     0.0") << "the default world's scouts walk out of sight at times";
  }
  EXPECT_NE(r.out.find("deviations from the paper"), std::string::npos);
  const std::string trials = slurp(dir + "/trials.csv");
  EXPECT_NE(trials.find(",none,"), std::string::npos);
  EXPECT_NE(trials.find(",replay,"), std::string::npos);
  const std::string sweep = slurp(dir + "/sweep.csv");
  EXPECT_EQ(sweep.rfind("key,value,follower,kind,trials,success_pct,success_ci95,step_change_pct,lost_share_pct\n", 0),
            0u);
  // 2 values x 3 followers x (1 kind + all).
  EXPECT_EQ(std::count(sweep.begin(), sweep.end(), '\n'), 1 + 2 * 3 * 2);
  const std::string md = slurp(dir + "/report.md");
  for (const char* part : {"## What the route buys", "off route % replay |", "## Out of sight of the route's landmarks",
                           "| kind | routes | scout % | route % | none % | replay % | lost % (route) |",
                           "## Deviations from the paper", "`occlusion`", "## Sweep: `slip`"})
    EXPECT_NE(md.find(part), std::string::npos) << part;
  for (const char* bad : {"--sweep slip", "--sweep 'target_distance=80'", "--followers route,ghost", "--sweep-trials 0",
                          "--preset no_such_preset"})
  {
    const Result b = run("lm_experiment", std::string("--trials 1 --quiet ") + bad);
    EXPECT_EQ(b.status, 2) << bad;
    EXPECT_EQ(b.out, "") << bad;
  }
}
TEST(LmCameraSurvey, TheCameraBesideTheTruthPerSettingAndBadSweepsRefused)
{
  const std::string dir = lm_nav::test::freshDir("camera_survey");
  const Result r = run("lm_camera_survey", "--trials 2 --sweep image_width=180 --quiet --out '" + dir + "out'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("the camera beside the truth (route follower, 2 trials per kind, seeds 1..2):"),
            std::string::npos)
      << r.out;
  for (const char* row : {"recall_clear_0-5", "precision", "band_differs", "distance_error_median", "success_camera"})
    EXPECT_NE(r.out.find(row), std::string::npos) << row;
  const std::string csv = lm_nav::test::slurp(dir + "out/perception.csv");
  EXPECT_EQ(csv.rfind("setting,frames,recall_clear_0-5,", 0), 0u) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3) << "a header, the default and image_width=180";
  EXPECT_NE(csv.find("\n\"image_width=180\","), std::string::npos) << csv;
  EXPECT_NE(lm_nav::test::slurp(dir + "out/perception.md").find("| figure | default | image_width=180 |"),
            std::string::npos);
  for (const char* bad : {"--sweep image_width", "--sweep image_width=4", "--params sensing=radar", "--trials 0"})
  {
    const Result b = run("lm_camera_survey", std::string("--quiet --out '") + dir + "bad' " + bad);
    EXPECT_EQ(b.status, 2) << bad;
    EXPECT_FALSE(b.err.empty()) << bad;
    EXPECT_FALSE(std::filesystem::exists(dir + "bad")) << bad;
  }
}

}  // namespace

namespace
{
TEST(LmWireSurvey, HandsEveryRouteOverALossyLinkPerShare)
{
  const Result r = run("lm_wire_survey", "--trials 4 --loss 0,1 --frame-payload 16 --max-tries 3");
  ASSERT_EQ(r.status, 0) << r.err;
  const size_t at = r.out.find("\nhand-over over a lossy link: ");
  ASSERT_NE(at, std::string::npos) << r.out;
  EXPECT_NE(r.out.find("routes, frames of 16 bytes, up to 3 tries a frame\n", at), std::string::npos) << r.out;
  // No loss: every route, every frame once; total loss: none, the first frame three times.
  const size_t none = r.out.find("\n0.00 ", at), all = r.out.find("\n1.00 ", at);
  ASSERT_NE(none, std::string::npos) << r.out;
  ASSERT_NE(all, std::string::npos) << r.out;
  const std::string row0 = r.out.substr(none + 1, r.out.find('\n', none + 1) - none - 1);
  const std::string row1 = r.out.substr(all + 1, r.out.find('\n', all + 1) - all - 1);
  std::istringstream s0(row0), s1(row1);
  double loss, delivered, given_up, frames, sendings, bytes, damaged, refused, wrong;
  s0 >> loss >> delivered >> given_up >> frames >> sendings >> bytes >> damaged >> refused >> wrong;
  EXPECT_EQ(delivered, 100.0) << row0;
  EXPECT_EQ(sendings, frames) << row0;
  EXPECT_EQ(wrong, 0) << row0;
  s1 >> loss >> delivered >> given_up >> frames >> sendings >> bytes >> damaged >> refused >> wrong;
  EXPECT_EQ(delivered, 0.0) << row1;
  EXPECT_EQ(given_up, 100.0) << row1;
  EXPECT_EQ(sendings, 3.0) << row1;
  EXPECT_EQ(damaged, refused) << row1;
  EXPECT_EQ(run("lm_wire_survey", "--trials 4").out.find("lossy link"), std::string::npos) << "only with --loss";
}
}  // namespace

namespace
{
const char* kColonyStudy =
    "--seeds 3 --ticks 700 --foragers 1,2 --headline 2 --arms shared,search,oracle --loss 0,0.5 --link-rate 1 "
    "--world home=5:5,target_min_distance=15,target_max_distance=25,sources=2,source_amount=10 --quiet";

TEST(LmColony, WritesTheStudyAndShardsMergeIntoTheSameFiles)
{
  const std::string dir = lm_nav::test::processTempDir() + "colony/";
  std::filesystem::create_directories(dir);
  const Result whole = run("lm_colony", std::string(kColonyStudy) + " --out " + dir + "whole");
  ASSERT_EQ(whole.status, 0) << whole.err;
  EXPECT_NE(whole.out.find("colony (2 scouts, 2 foragers, 700 ticks, 3 seeds): food per 1000 ticks\n  shared "),
            std::string::npos)
      << whole.out;
  const std::string runs = slurp(dir + "whole/runs.csv");
  // 2 sizes x 3 arms and one loss more, 3 seeds each, and the header.
  EXPECT_EQ(std::count(runs.begin(), runs.end(), '\n'), 1 + 7 * 3);
  EXPECT_NE(slurp(dir + "whole/report.md").find("## Against link loss (shared, 2 foragers)"), std::string::npos);
  EXPECT_NE(slurp(dir + "whole/report.md")
                .find(", the link carries 1 frame a tick (a scout stays in while its route is on the air)"),
            std::string::npos);
  const Result fast = run("lm_colony", "--link-rate 1001 --quiet");
  EXPECT_EQ(fast.status, 2);
  EXPECT_NE(fast.err.find("--link-rate"), std::string::npos) << fast.err;
  EXPECT_NE(slurp(dir + "whole/summary.csv").find("\n2,0,,,shared,3,"), std::string::npos);
  EXPECT_NE(slurp(dir + "whole/food_over_time.csv").find("\nsearch,700,"), std::string::npos);
  for (const char* k : {"1/2", "2/2"})
  {
    const Result part = run("lm_colony", std::string(kColonyStudy) + " --jobs 1 --shard " + k + " --out " + dir +
                                             "part" + std::string(k).substr(0, 1));
    ASSERT_EQ(part.status, 0) << part.err;
  }
  const Result merged = run("lm_colony", "merge " + dir + "part2 " + dir + "part1 --out " + dir + "merged");
  ASSERT_EQ(merged.status, 0) << merged.err;
  for (const char* f : {"runs.csv", "summary.csv", "food_over_time.csv", "report.md"})
    EXPECT_EQ(slurp(dir + "merged/" + f), slurp(dir + "whole/" + f)) << f;
  const Result missing = run("lm_colony", "merge " + dir + "part1 --out " + dir + "merged2");
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("2/2"), std::string::npos) << missing.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "merged2"));
}
}  // namespace

namespace
{
TEST(LmColony, AWorldFileChangedBeforeTheMergeIsRefused)
{
  const std::string dir = lm_nav::test::processTempDir() + "colony_changed_world/";
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(kFixtures + "/worlds/valid/colony.yaml", dir + "w.yaml",
                             std::filesystem::copy_options::overwrite_existing);
  const std::string study = "--world-file " + dir + "w.yaml --seeds 2 --ticks 300 --foragers 1 --arms shared --quiet";
  for (const char* k : {"1", "2"})
  {
    const Result part = run("lm_colony", study + " --shard " + k + "/2 --out " + dir + "s" + k);
    ASSERT_EQ(part.status, 0) << part.err;
    EXPECT_NE(slurp(dir + "s" + k + "/shard.txt").find("\ndigest-world: "), std::string::npos);
  }
  const Result same = run("lm_colony", "merge " + dir + "s1 " + dir + "s2 --out " + dir + "m1");
  EXPECT_EQ(same.status, 0) << same.err;
  std::ofstream(dir + "w.yaml", std::ios::app) << "# edited\n";
  const Result r = run("lm_colony", "merge " + dir + "s1 " + dir + "s2 --out " + dir + "m2");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  const std::string prefix = "lm_colony: " + dir + "s1: field 'digest-world' is '";
  EXPECT_EQ(r.err.compare(0, prefix.size(), prefix), 0) << r.err;
  EXPECT_NE(r.err.find("(it changed since the shards ran)"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "m2"));
}

TEST(LmTrial, RefusesAColonysWorldNamingTheFileAndField)
{
  const std::string colony = kFixtures + "/worlds/valid/colony.yaml";
  for (const std::string tool : {"lm_trial", "lm_experiment"})
  {
    const Result r = run(tool, "--world " + colony + (tool == "lm_experiment" ? " --trials 1 --quiet" : ""));
    EXPECT_EQ(r.status, 2) << tool;
    EXPECT_EQ(r.err, tool + ": " + colony +
                         ": field 'target': missing: a trial's world needs one (a world of food sources is a "
                         "colony's)\n")
        << tool;
    EXPECT_EQ(r.out, "") << tool;
  }
  const Result study =
      run("lm_colony", "--world-file " + colony + " --seeds 2 --ticks 600 --foragers 1,3 --arms shared,oracle --quiet");
  EXPECT_EQ(study.status, 0) << study.err;
  EXPECT_NE(study.out.find("colony (2 scouts, 3 foragers, 600 ticks, 2 seeds): food per 1000 ticks\n  shared "),
            std::string::npos)
      << study.out;
  const Result missing = run("lm_colony", "--world-file /nonexistent.yaml");
  EXPECT_EQ(missing.status, 2);
  EXPECT_EQ(missing.err, "lm_colony: /nonexistent.yaml: cannot open the file\n");
  const Result shown = run("lm_world", "show " + colony);
  EXPECT_EQ(shown.status, 0) << shown.err;
  EXPECT_NE(shown.out.find("food sources: 2, 28 units, 23.2 to 25.5 cells from home\n"), std::string::npos)
      << shown.out;
}
}  // namespace
