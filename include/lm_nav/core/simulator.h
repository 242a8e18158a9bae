// The simulated world in motion: owns the world and the robots' true poses, turns actions into
// motion and poses into observations. Controllers only ever see the observations.
#ifndef LM_NAV_CORE_SIMULATOR_H
#define LM_NAV_CORE_SIMULATOR_H

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "lm_nav/core/locator.h"
#include "lm_nav/core/sensors.h"

namespace lm_nav
{
namespace core
{
struct SimParams
{
  SensorParams sensors;
  KinematicsParams kinematics;
  /// Motion noise: the chance that an action comes out wrong (a move that does not happen, a
  /// turn of 0 or 2 steps instead of 1), drawn from the simulator's stream; the robot is not told.
  /// 0 is the paper's world.
  double slip = 0.0;
  Sensing sensing = Sensing::Truth;
  CameraParams camera;  ///< with sensing=camera
  /// With sensing=camera, what makes each simulator's camera: set by the tool that runs the trial
  /// (the core has no camera of its own).
  std::shared_ptr<const LocatorFactory> locator;
  void validate() const;
};

class Simulator
{
public:
  /// `rng` drives sensor noise and motion noise (slip).
  Simulator(const World& world, const SimParams& params, Rng rng);

  /// Adds a robot at a pose; robots do not block each other. Returns its id.
  int addRobot(const Pose& pose);
  /// Puts robot `id` at `pose` with no bump pending, as a robot leaving the nest of a colony
  /// starts a trip (the simulator's doing: a controller never moves a robot but by its actions).
  void place(int id, const Pose& pose);
  /// What robot `id` senses now (tick, locator, obstacle sensors, last bump).
  Observation observe(int id);
  /// Cells the other robots of a shared world hold this tick: they block moves and the IsLF/IsRF
  /// probes as obstacles do. Empty by default, and then nothing changes.
  void setOccupied(std::vector<Cell> cells)
  {
    occupied_ = std::move(cells);
  }
  /// Applies robot `id`'s action for this tick.
  void apply(int id, Action action);
  /// Ends the tick.
  void advance()
  {
    ++tick_;
  }
  int tick() const
  {
    return tick_;
  }

  /// Ground truth, for judging, drawing and tf only: never for a controller.
  const Pose& pose(int id) const
  {
    return robots_.at(static_cast<size_t>(id)).pose;
  }
  const World& world() const
  {
    return world_;
  }
  const SimParams& params() const
  {
    return params_;
  }
  /// Judge: the object cell is visible from the robot and within `reach`.
  bool reached(int id, Cell object, double reach) const;

private:
  struct Robot
  {
    Pose pose;
    bool bump = false;
    ProbeDirections probes;
  };
  /// Where the landmarks near the square of kNearSide cells holding `c` (inside the grid) lie in
  /// near_pool_, found when a robot first observes from the square.
  std::pair<uint32_t, uint32_t> landmarksNearSquare(Cell c);
  static constexpr int kNearSide = 4;

  const World& world_;
  SimParams params_;
  Rng rng_;
  std::vector<Robot> robots_;
  std::vector<Cell> occupied_;
  std::unique_ptr<Locator> locator_;  ///< with sensing=camera
  bool occupied(Cell c) const;
  /// Squares of kNearSide x kNearSide cells, row by row: each one's first entry in near_pool_ and
  /// its count, or kUnknown before its first observation. Robots visit a small part of the grid.
  static constexpr uint32_t kUnknown = UINT32_MAX;
  std::vector<std::pair<uint32_t, uint32_t>> near_;
  std::vector<uint32_t> near_pool_;
  int tick_ = 1;  ///< steps are numbered from 1, as in the paper's example
};

}  // namespace core
}  // namespace lm_nav

#endif  // LM_NAV_CORE_SIMULATOR_H
