// Topic names, frame ids and queue depths of the lm_nav graph, in one place.
#ifndef LM_NAV_ROS_NAMES_H
#define LM_NAV_ROS_NAMES_H

namespace lm_nav
{
namespace names
{
// Per robot, relative to its namespace.
constexpr const char* kObservation = "observation";
constexpr const char* kCommand = "command";
constexpr const char* kStatus = "status";
constexpr const char* kPath = "path";
constexpr const char* kRoute = "route";
constexpr const char* kRouteCompact = "route_compact";  ///< the same route as CompactRoute
/// What a scout that gave up had packed: for the trial's figures only, never a route to follow.
constexpr const char* kUnfinishedRoute = "unfinished_route";
// The world, from the simulator.
constexpr const char* kClock = "/clock";
constexpr const char* kMap = "map";
constexpr const char* kLandmarks = "landmarks";
constexpr const char* kRouteMarkers = "route_markers";
constexpr const char* kResult = "result";  ///< the trial's figures when it is over (latched)
constexpr const char* kTrial = "/trial";   ///< a new trial started by the simulator's reset (latched)
// The route store.
constexpr const char* kRoutes = "routes";
constexpr const char* kGetRoute = "get_route";
constexpr const char* kStoreRoute = "store_route";  ///< answers once the route is on disk
constexpr const char* kColonyDeliveries = "colony/deliveries";
constexpr const char* kColonyFood = "colony/food";      ///< the food left, for rviz (latched)
constexpr const char* kColonyRobots = "colony/robots";  ///< a marker in each robot's frame (latched)
constexpr const char* kColonyResult = "colony/result";  ///< the colony run's figures at its end (latched)

constexpr const char* kOdom = "odom";  ///< nav_msgs/Odometry of the robot's commanded motion
/// A robot's camera (sensor_msgs/Image, rgb8, with camera_info beside it) and what lm_perception
/// reads in it (lm_nav/Observation: landmarks and objects only, stamped as the image).
constexpr const char* kCameraImage = "camera/image_raw";
constexpr const char* kCameraLandmarks = "camera/landmarks";

/// Deep queues on the lockstep topics: a recorder must not lose ticks when a trial runs at full
/// speed.
constexpr int kLockstepQueue = 1000;
constexpr int kCommandInQueue = 10;
/// Live, one observation comes at a time; from a bag they come at the recorded pace, and a robot
/// busy with one must not lose the next.
constexpr int kObservationInQueue = kLockstepQueue;
}  // namespace names
}  // namespace lm_nav

#endif  // LM_NAV_ROS_NAMES_H
