// Micro-benchmarks of the hot paths (Google Benchmark): one observation, one scout tick, one
// follower tick, one generated world of each kind, packing a raw route as lm_route does, and the
// oracle's shortest path across a world, and many robots in one world.
// scripts/bench.sh runs them and compares each figure with bench/baseline.json.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "lm_nav/core/follower.h"
#include "lm_nav/core/mission_run.h"
#include "lm_nav/core/scout.h"
#include "lm_nav/core/sensors.h"
#include "lm_nav/core/simulator.h"
#include "lm_nav/core/trial_params.h"
#include "lm_nav/lab/colony.h"
#include "lm_nav/lab/colony_study.h"
#include "lm_nav/lab/generator.h"
#include "lm_nav/lab/route_io.h"
#include "lm_nav/lab/shortest_path.h"
#include "lm_nav/vision/camera.h"

namespace
{
using namespace lm_nav::core;
using namespace lm_nav::lab;

/// The world the tick benchmarks run on: obstacles, regular landmarks, as in the batch.
World benchWorld()
{
  GeneratorParams p;
  p.obstacles = true;
  Rng rng(500);
  return generateWorld(p, rng);
}

void BM_Observe(benchmark::State& state)
{
  const World w = benchWorld();
  SensorParams sp;
  Rng rng(7);
  // Random poses on free cells, drawn before timing.
  std::vector<Pose> poses;
  while (poses.size() < 4096)
  {
    const Cell c{rng.uniformInt(0, w.width() - 1), rng.uniformInt(0, w.height() - 1)};
    if (w.isFree(c))
      poses.push_back(poseAt(c, rng.uniformInt(0, 7) * 45.0));
  }
  size_t i = 0;
  for (auto _ : state)
  {
    benchmark::DoNotOptimize(observe(w, poses[i % poses.size()], false, static_cast<int>(i), sp, rng));
    ++i;
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_Observe);

/// The oracle's planner from home to the target of the tick benchmarks' world (A*, 8-connected).
void BM_ShortestPath(benchmark::State& state)
{
  const World w = benchWorld();
  for (auto _ : state)
    benchmark::DoNotOptimize(shortestPath(w, w.home().cell, w.target()->cell));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_ShortestPath);

/// Poses on free cells of `w`, drawn before timing.
std::vector<Pose> freePoses(const World& w, Rng& rng)
{
  std::vector<Pose> poses;
  while (poses.size() < 4096)
  {
    const Cell c{rng.uniformInt(0, w.width() - 1), rng.uniformInt(0, w.height() - 1)};
    if (w.isFree(c))
      poses.push_back(poseAt(c, rng.uniformInt(0, 7) * 45.0));
  }
  return poses;
}

/// The camera at its default size: one frame rendered (state.range(0) = 1) or rendered and read
/// by the detector (2), frames per second.
void BM_Camera(benchmark::State& state)
{
  const World w = benchWorld();
  const CameraParams camera;
  const SensorParams sensors;
  Rng rng(7);
  const std::vector<Pose> poses = freePoses(w, rng);
  const lm_nav::vision::Palette palette = lm_nav::vision::Palette::forWorld(w);
  lm_nav::vision::Renderer renderer(camera, sensors);
  lm_nav::vision::Detector detector(camera);
  cv::Mat frame;
  std::vector<lm_nav::vision::Detection> found;
  size_t i = 0;
  for (auto _ : state)
  {
    renderer.render(w, palette, poses[i % poses.size()], frame, rng);
    if (state.range(0) == 2)
      detector.detect(frame, palette, found);
    benchmark::DoNotOptimize(frame.data);
    ++i;
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_Camera)->Arg(1)->Arg(2);

/// One tick of a robot: observe, the controller's step, the action. A fresh robot and controller
/// start from home every `kLeg` ticks or when the controller is done.
template <typename MakeController>
void runTicks(benchmark::State& state, const World& w, MakeController make)
{
  constexpr int kLeg = 2000;
  const TrialParams tp;
  std::unique_ptr<Simulator> sim;
  std::unique_ptr<Controller> controller;
  int id = 0, ticks = kLeg;
  for (auto _ : state)
  {
    if (ticks >= kLeg || controller->done())
    {
      sim = std::make_unique<Simulator>(w, tp.sim, Rng(11));
      id = sim->addRobot(poseAt(w.home().cell, w.home().heading_deg));
      controller = make();
      ticks = 0;
    }
    const Observation obs = sim->observe(id);
    sim->apply(id, controller->step(obs));
    sim->advance();
    ++ticks;
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}

void BM_ScoutTick(benchmark::State& state)
{
  const World w = benchWorld();
  ScoutParams sp;
  sp.target_colour = w.target()->colour;
  uint64_t seed = 1;
  runTicks(state, w, [&] { return std::make_unique<Scout>(sp, Rng(seed++)); });
}
BENCHMARK(BM_ScoutTick);

/// N scouts in one world, each with its own simulator, blocking each other as lm_sim's robots do
/// (every robot is told the cells the others hold before it moves): a tick is every robot's
/// observe, step and move. Items are robot ticks, so N = 1 and N = 64 compare per robot; the
/// colony's scale goal is 500,000 robot ticks/s per core at N = 64.
void BM_SharedWorldTicks(benchmark::State& state)
{
  const World w = benchWorld();
  const int n = static_cast<int>(state.range(0));
  ScoutParams sp;
  sp.target_colour = "nothing";  // never found: every robot walks for the whole run
  const TrialParams tp;
  std::vector<std::unique_ptr<Simulator>> sims;
  std::vector<std::unique_ptr<Controller>> robots;
  std::vector<Cell> cells;
  Rng place(3);
  for (int r = 0; r < n; ++r)
  {
    sims.push_back(std::make_unique<Simulator>(w, tp.sim, Rng(100 + static_cast<uint64_t>(r))));
    Cell c{0, 0};
    do
      c = Cell{place.uniformInt(0, w.width() - 1), place.uniformInt(0, w.height() - 1)};
    while (!w.isFree(c) || std::find(cells.begin(), cells.end(), c) != cells.end());
    cells.push_back(c);
    sims.back()->addRobot(poseAt(c, 45.0 * place.uniformInt(0, 7)));
    robots.push_back(std::make_unique<Scout>(sp, Rng(200 + static_cast<uint64_t>(r))));
  }
  std::vector<Cell> others;
  for (auto _ : state)
  {
    for (int r = 0; r < n; ++r)
    {
      others.clear();
      for (int o = 0; o < n; ++o)
      {
        if (o != r)
          others.push_back(cells[static_cast<size_t>(o)]);
      }
      Simulator& sim = *sims[static_cast<size_t>(r)];
      sim.setOccupied(others);
      sim.apply(0, robots[static_cast<size_t>(r)]->step(sim.observe(0)));
      sim.advance();
      cells[static_cast<size_t>(r)] = World::cellOf(sim.pose(0).x, sim.pose(0).y);
    }
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * n);
}
BENCHMARK(BM_SharedWorldTicks)->Arg(1)->Arg(8)->Arg(64);

/// The colony itself (lab::Colony): 2 scouts and N - 2 foragers in the colony's default world,
/// every robot at work (the scouts search while routes are live). Items are robot ticks, robots
/// at the nest included: what the colony's scale goal counts.
void BM_ColonyTicks(benchmark::State& state)
{
  GeneratorParams g;
  applyGeneratorSpec(g, kColonyWorld);
  Rng rng(1);
  const World w = generateWorld(g, rng);
  ColonyParams cp;
  cp.scouts = 2;
  cp.foragers = static_cast<int>(state.range(0)) - 2;
  cp.ticks = kMaxColonyTicks;
  cp.scouts_idle = ScoutIdle::Search;
  const TrialParams tp = colonyRobots(TrialParams());
  auto colony = std::make_unique<Colony>(w, tp, cp, ColonyStrategy::Shared, 1);
  for (auto _ : state)
    colony->step();
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * state.range(0));
  state.counters["delivered"] = colony->result().delivered();
}
BENCHMARK(BM_ColonyTicks)->Arg(8)->Arg(64);

void BM_FollowerTick(benchmark::State& state)
{
  const World w = benchWorld();
  const TrialParams tp;
  // The route of the first seed whose scout finds the target.
  ScoutRun scout;
  for (uint64_t seed = 1; !scout.found && seed < 100; ++seed)
    scout = runScout(w, tp, seed);
  if (!scout.found)
  {
    state.SkipWithError("no scout found the target");
    return;
  }
  const std::vector<PlanStep> plan = scout.packed.plan(tp.follower.frontSides());
  uint64_t seed = 1;
  runTicks(state, w, [&] { return std::make_unique<Follower>(plan, w.target()->colour, tp.follower, Rng(seed++)); });
}
BENCHMARK(BM_FollowerTick);

void BM_Generate(benchmark::State& state, const char* spec)
{
  GeneratorParams p;
  applyGeneratorSpec(p, spec);
  // One generator for every world, as the batch keeps one per thread.
  WorldGenerator generator;
  uint64_t seed = 1000;
  for (auto _ : state)
  {
    Rng rng(seed++);
    benchmark::DoNotOptimize(generator.generate(p, rng));
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK_CAPTURE(BM_Generate, no_regular, "obstacles=no,landmarks=regular")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Generate, no_irregular, "obstacles=no,landmarks=irregular")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Generate, yes_regular, "obstacles=yes,landmarks=regular")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Generate, yes_irregular, "obstacles=yes,landmarks=irregular")->Unit(benchmark::kMicrosecond);

void BM_Pack(benchmark::State& state)
{
  // 10^5 raw triples as lm_route reads them: 25 landmarks drifting in and out of view; read,
  // packed as a stream and written, as lm_route pack does.
  std::string text = std::string(kRawHeader) + "\n";
  const char* dirs[] = {"R", "FR", "F", "FL", "L"};
  int64_t triples = 0;
  for (int step = 1; triples < 100000; ++step)
  {
    for (int k = 0; k < 25 && triples < 100000; ++k)
    {
      if (((step / (7 + k)) + k) % 3 == 0)
      {
        text += std::to_string(step) + "," + dirs[(step + k) % 5] + ",lm_" + std::to_string(k) + "\n";
        ++triples;
      }
    }
  }
  for (auto _ : state)
  {
    std::istringstream in(text);
    std::string out;
    StreamingRoutePacker packer([&out](const RouteRecord& r) { appendRecord(out, r); });
    readRawTriples(in, [&](const RawTriple& t) { packer.add(t); });
    packer.finish();
    benchmark::DoNotOptimize(out);
  }
  state.SetItemsProcessed(state.iterations() * triples);
}
BENCHMARK(BM_Pack)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
