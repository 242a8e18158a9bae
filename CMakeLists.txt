cmake_minimum_required(VERSION 3.10)
project(lm_nav)
# The set-up scripts under scripts/ are run from the source tree, never installed.
#catkin_lint: ignore uninstalled_script
# lm_micro_benchmarks alone is built and not installed (catkin_lint reports it at the end of the
# file, where no ignore_once can reach): every other target is in an install() below.
#catkin_lint: ignore uninstalled_target

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

find_package(catkin REQUIRED COMPONENTS
  geometry_msgs image_transport message_generation nav_msgs nodelet pluginlib rosbag roscpp rosgraph_msgs
  sensor_msgs std_msgs std_srvs tf2 tf2_msgs tf2_ros visualization_msgs)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)

add_message_files(FILES ColonyDelivery.msg ColonyResult.msg Command.msg CompactRoute.msg FollowerResult.msg Landmark.msg Observation.msg PackedRoute.msg
  RobotStatus.msg RouteEntry.msg ScoutResult.msg Trial.msg TrialResult.msg)
add_service_files(FILES GetRoute.srv LoadWorld.srv Reset.srv StoreRoute.srv)
generate_messages(DEPENDENCIES std_msgs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES lm_nav_core lm_nav_vision lm_nav_lab lm_nav_ros lm_nav_ros_vision
  CATKIN_DEPENDS
    geometry_msgs image_transport message_runtime nav_msgs nodelet pluginlib rosbag roscpp rosgraph_msgs sensor_msgs
    std_msgs std_srvs tf2 tf2_msgs tf2_ros visualization_msgs
  DEPENDS OpenCV
)

# ---------------------------------------------------------------------------
# lm_nav_core: the method, ROS-free and OpenCV-free: world, sensors, simulator,
# automata, behaviours, route, scout, follower, mission. It is deliberately not
# given the catkin include directories, so a ROS header included here fails to
# compile. The scout and follower nodes link only this.
# ---------------------------------------------------------------------------
add_library(lm_nav_core
  src/lm_core/direction.cpp
  src/lm_core/rng.cpp
  src/lm_core/streams.cpp
  src/lm_core/world.cpp
  src/lm_core/observation.cpp
  src/lm_core/sensors.cpp
  src/lm_core/route.cpp
  src/lm_core/route_codec.cpp
  src/lm_core/automaton.cpp
  src/lm_core/behaviours.cpp
  src/lm_core/simulator.cpp
  src/lm_core/scout.cpp
  src/lm_core/follower.cpp
  src/lm_core/param_table.cpp
  src/lm_core/param_text.cpp
  src/lm_core/trial_params.cpp
  src/lm_core/mission.cpp
  src/lm_core/mission_run.cpp
)
target_include_directories(lm_nav_core PUBLIC include)

# ---------------------------------------------------------------------------
# lm_nav_vision: the simulated camera (renderer) and the landmark detector that reads its images,
# ROS-free, over OpenCV; a camera locator plugs them into a simulator (sensing=camera).
# ---------------------------------------------------------------------------
add_library(lm_nav_vision
  src/lm_vision/palette.cpp
  src/lm_vision/renderer.cpp
  src/lm_vision/detector.cpp
  src/lm_vision/camera_locator.cpp
)
target_include_directories(lm_nav_vision PUBLIC include)
target_link_libraries(lm_nav_vision PUBLIC lm_nav_core ${OpenCV_LIBS})

# ---------------------------------------------------------------------------
# lm_nav_lab: what experiments need around the method: world generation, world
# and route files, trials, batch experiments and reports, pictures.
# ---------------------------------------------------------------------------
add_library(lm_nav_lab
  src/lm_lab/coverage.cpp
  src/lm_lab/generator.cpp
  src/lm_lab/world_io.cpp
  src/lm_lab/render.cpp
  src/lm_lab/route_io.cpp
  src/lm_lab/baselines.cpp
  src/lm_lab/presets.cpp
  src/lm_lab/studies.cpp
  src/lm_lab/report_md.cpp
  src/lm_lab/search_split.cpp
  src/lm_lab/shortest_path.cpp
  src/lm_lab/lossy_link.cpp
  src/lm_lab/colony.cpp
  src/lm_lab/colony_study.cpp
  src/lm_lab/off_route.cpp
  src/lm_lab/trial.cpp
  src/lm_lab/trial_csv.cpp
  src/lm_lab/trial_render.cpp
  src/lm_lab/experiment.cpp
  src/lm_lab/output_files.cpp
  src/lm_lab/yaml_text.cpp
  src/lm_lab/perception.cpp
  src/lm_lab/palette_io.cpp
)
target_include_directories(lm_nav_lab PUBLIC include)
target_link_libraries(lm_nav_lab PUBLIC lm_nav_core lm_nav_vision ${OpenCV_LIBS} Threads::Threads PRIVATE yaml-cpp)

# ---------------------------------------------------------------------------
# Command-line tools (no ROS): they land in devel/lib/lm_nav like any node.
# ---------------------------------------------------------------------------
# The tools' command lines (CLI11, header-only, compiled once here) and where config/ is.
find_package(CLI11 REQUIRED)
add_library(lm_nav_cli STATIC src/tools/cli.cpp src/tools/config_dir.cpp)
target_link_libraries(lm_nav_cli PUBLIC lm_nav_lab PRIVATE CLI11::CLI11)

# The tools find config/ at run time beside their own lib/lm_nav directory: the devel space gets a
# link to the source tree's, the install space a copy. No source path is compiled in.
file(MAKE_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_SHARE_DESTINATION})
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/config ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_SHARE_DESTINATION}/config SYMBOLIC)
foreach(tool lm_world lm_route lm_wire_survey lm_trial lm_experiment lm_benchmark lm_camera_survey lm_colony)
  add_executable(${tool} src/tools/${tool}.cpp)
  target_link_libraries(${tool} lm_nav_cli)
endforeach()
target_sources(lm_experiment PRIVATE src/tools/experiment_shards.cpp)
target_sources(lm_colony PRIVATE src/tools/experiment_shards.cpp)

# Micro-benchmarks (Google Benchmark), run by scripts/bench.sh; never part of the tests, never
# installed. -DLM_NAV_BUILD_BENCHMARKS=OFF builds without Google Benchmark.
option(LM_NAV_BUILD_BENCHMARKS "build lm_micro_benchmarks (needs Google Benchmark)" ON)
if(LM_NAV_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(lm_micro_benchmarks bench/micro_benchmarks.cpp)
  target_link_libraries(lm_micro_benchmarks lm_nav_lab benchmark::benchmark)
endif()

# ---------------------------------------------------------------------------
# ROS nodes: thin wrappers over the core. Only they get the catkin include
# directories; message conversion lives in one place (lm_nav_ros).
# ---------------------------------------------------------------------------
macro(lm_nav_ros_target target)
  target_include_directories(${target} PRIVATE include ${catkin_INCLUDE_DIRS})
  target_link_libraries(${target} lm_nav_core ${catkin_LIBRARIES})
  add_dependencies(${target} ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})
endmacro()

add_library(lm_nav_ros src/lm_ros/conversions.cpp src/lm_ros/params.cpp src/lm_ros/robot_link.cpp src/lm_ros/compact_route.cpp
  src/lm_ros/frames.cpp src/lm_ros/graph.cpp)
lm_nav_ros_target(lm_nav_ros)
# Images in and out: the simulator's camera topic and lm_perception's reading of any camera.
add_library(lm_nav_ros_vision src/lm_ros/perception.cpp)
lm_nav_ros_target(lm_nav_ros_vision)
target_link_libraries(lm_nav_ros_vision lm_nav_ros lm_nav_vision)
add_library(lm_nav_route_archive src/lm_route_store/route_archive.cpp)
lm_nav_ros_target(lm_nav_route_archive)
target_link_libraries(lm_nav_route_archive lm_nav_ros)

# The trial's figures as a message: for the simulator and the batch driver.
add_library(lm_nav_ros_lab src/lm_ros/trial_result.cpp)
lm_nav_ros_target(lm_nav_ros_lab)
target_link_libraries(lm_nav_ros_lab lm_nav_ros lm_nav_lab)

# The simulator, scout, follower and store as nodelets (nodelet_plugins.xml); each node's executable
# is the same class run alone.
add_library(lm_nav_nodelets src/lm_nodelets/nodelets.cpp src/lm_sim/sim_node.cpp src/lm_sim/sim_params.cpp
  src/lm_sim/robot_publisher.cpp)
lm_nav_ros_target(lm_nav_nodelets)
target_include_directories(lm_nav_nodelets PRIVATE src)
target_link_libraries(lm_nav_nodelets lm_nav_ros_lab lm_nav_ros_vision lm_nav_route_archive)

add_executable(lm_sim src/lm_sim/main.cpp)
lm_nav_ros_target(lm_sim)
target_link_libraries(lm_sim lm_nav_nodelets)
add_executable(lm_batch src/lm_batch/batch_node.cpp)
lm_nav_ros_target(lm_batch)
target_link_libraries(lm_batch lm_nav_ros_lab)
add_executable(lm_scout src/lm_scout/main.cpp)
lm_nav_ros_target(lm_scout)
target_link_libraries(lm_scout lm_nav_ros)
add_executable(lm_follower src/lm_follower/main.cpp)
lm_nav_ros_target(lm_follower)
target_link_libraries(lm_follower lm_nav_ros)
add_executable(lm_perception src/lm_perception/main.cpp)
lm_nav_ros_target(lm_perception)
target_link_libraries(lm_perception lm_nav_ros_vision lm_nav_lab)
add_executable(lm_colony_sim src/lm_colony_sim/main.cpp)
lm_nav_ros_target(lm_colony_sim)
target_link_libraries(lm_colony_sim lm_nav_ros lm_nav_lab)

add_executable(lm_route_store src/lm_route_store/main.cpp)
lm_nav_ros_target(lm_route_store)
target_link_libraries(lm_route_store lm_nav_route_archive)

install(TARGETS lm_nav_core lm_nav_vision lm_nav_lab lm_nav_cli
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(TARGETS lm_nav_ros lm_nav_ros_vision lm_nav_route_archive lm_nav_ros_lab lm_nav_nodelets
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(TARGETS lm_batch lm_benchmark lm_camera_survey lm_colony lm_colony_sim lm_experiment lm_follower lm_perception lm_route
  lm_route_store lm_scout lm_sim
  lm_trial lm_wire_survey
  lm_world
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
# roslaunch with an exit status that says whether every node ended well.
catkin_install_python(PROGRAMS scripts/lm_launch DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/
  DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION}
)
# In the workspace, config and launch are links to the repository's folders: "DIR/." names what
# they lead to, or CMake would install the links themselves.
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY config/. DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/config)
install(DIRECTORY launch/. DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/launch)

# ---------------------------------------------------------------------------
# Tests: gtest on the core, no master needed.
# ---------------------------------------------------------------------------
if(CATKIN_ENABLE_TESTING)
  # One binary per layer under test, each with the test helpers (test/include) and the paths of the
  # fixtures, the config and the tools. The core's tests link the lab too: generated worlds and
  # whole trials are their fixtures.
  function(lm_nav_gtest target)
    catkin_add_gtest(${target} ${ARGN} test/test_main.cpp)
    if(TARGET ${target})
      target_include_directories(${target} PRIVATE test/include)
      target_link_libraries(${target} lm_nav_lab)
      target_compile_definitions(${target} PRIVATE
        LM_NAV_TEST_FIXTURES="${PROJECT_SOURCE_DIR}/test/fixtures"
        LM_NAV_FUZZ_CORPUS="${PROJECT_SOURCE_DIR}/fuzz/corpus/route_codec"
        LM_NAV_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config"
        LM_NAV_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts"
        LM_ROUTE_EXE="$<TARGET_FILE:lm_route>"
        LM_NAV_BIN_DIR="$<TARGET_FILE_DIR:lm_route>")
      add_dependencies(${target} lm_route lm_trial lm_world lm_experiment lm_benchmark lm_wire_survey lm_colony
        lm_camera_survey)
    endif()
  endfunction()
  lm_nav_gtest(lm_nav_core_test
    test/core/test_automaton.cpp
    test/core/test_behaviours.cpp
    test/core/test_direction.cpp
    test/core/test_follower.cpp
    test/core/test_food_sources.cpp
    test/core/test_follower_rules.cpp
    test/core/test_mission.cpp
    test/core/test_params.cpp
    test/core/test_rng.cpp
    test/core/test_route.cpp
    test/core/test_route_codec.cpp
    test/core/test_route_stream.cpp
    test/core/test_scout.cpp
    test/core/test_sensor_shortcuts.cpp
    test/core/test_sensors.cpp
    test/core/test_side_bypass.cpp
    test/core/test_slip.cpp
    test/core/test_world.cpp)
  lm_nav_gtest(lm_nav_lab_test
    test/lab/test_ablation.cpp
    test/lab/test_baselines.cpp
    test/lab/test_colony.cpp
    test/lab/test_colony_study.cpp
    test/lab/test_coverage.cpp
    test/lab/test_generator.cpp
    test/lab/test_lossy_link.cpp
    test/lab/test_off_route.cpp
    test/lab/test_output_files.cpp
    test/lab/test_paper_table.cpp
    test/lab/test_presets.cpp
    test/lab/test_report_text.cpp
    test/lab/test_search_split.cpp
    test/lab/test_shortest_path.cpp
    test/lab/test_sweeps.cpp
    test/lab/test_world_io.cpp)
  lm_nav_gtest(lm_nav_vision_test test/vision/test_vision.cpp)
  lm_nav_gtest(lm_nav_tools_test
    test/tools/test_check_goals.cpp
    test/tools/test_cli.cpp
    test/tools/test_lm_route.cpp
    test/tools/test_lm_route_codec.cpp
    test/tools/test_pin.cpp
    test/tools/test_reliability.cpp
    test/tools/test_reproduction.cpp
    test/tools/test_shards.cpp
    test/tools/test_tools.cpp)

  # Message conversion and the route archive: no master needed.
  catkin_add_gtest(lm_nav_ros_unit_test test/ros/test_conversions.cpp test/ros/test_route_archive.cpp
    test/ros/test_route_wire.cpp test/ros/test_compact_route.cpp test/ros/test_frames.cpp
    test/ros/test_trial_result.cpp test/ros/test_perception.cpp test/test_main.cpp)
  if(TARGET lm_nav_ros_unit_test)
    lm_nav_ros_target(lm_nav_ros_unit_test)
    target_include_directories(lm_nav_ros_unit_test PRIVATE test/include)
    target_link_libraries(lm_nav_ros_unit_test lm_nav_route_archive lm_nav_ros_lab lm_nav_ros_vision)
    target_compile_definitions(lm_nav_ros_unit_test PRIVATE LM_NAV_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
  endif()

  # The whole experiment through ROS, checked against the headless run with the same seed.
  find_package(rostest REQUIRED)
  add_rostest_gtest(lm_nav_experiment_test test/ros/experiment.test test/ros/test_experiment.cpp)
  lm_nav_ros_target(lm_nav_experiment_test)
  target_link_libraries(lm_nav_experiment_test lm_nav_ros lm_nav_lab)
  add_dependencies(lm_nav_experiment_test lm_sim lm_scout lm_follower lm_route_store lm_nav_nodelets)
  add_rostest(test/ros/experiment_nodelets.test DEPENDENCIES lm_nav_experiment_test)

  # REP-105 frames and odometry drift under slip, through tf2.
  add_rostest_gtest(lm_nav_frames_test test/ros/frames.test test/ros/test_frames_ros.cpp)
  lm_nav_ros_target(lm_nav_frames_test)
  add_dependencies(lm_nav_frames_test lm_sim lm_scout lm_follower lm_route_store)

  # The experiment through the nodes writes lm_experiment's CSVs.
  add_rostest_gtest(lm_nav_table3_test test/ros/table3.test test/ros/test_table3.cpp)
  target_compile_definitions(lm_nav_table3_test PRIVATE LM_NAV_BIN_DIR="$<TARGET_FILE_DIR:lm_sim>")
  target_include_directories(lm_nav_table3_test PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(lm_nav_table3_test ${catkin_LIBRARIES})
  add_dependencies(lm_nav_table3_test lm_sim lm_scout lm_follower lm_batch lm_experiment lm_nav_nodelets)

  # Whole launches end by themselves with the headless trial's figures; a failed node fails lm_launch.
  add_rostest_gtest(lm_nav_launch_ends_test test/ros/launch_ends.test test/ros/test_launch_ends.cpp)
  lm_nav_ros_target(lm_nav_launch_ends_test)
  target_compile_definitions(lm_nav_launch_ends_test PRIVATE LM_NAV_BIN_DIR="$<TARGET_FILE_DIR:lm_sim>"
    LM_NAV_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config" LM_NAV_TEST_DIR="${PROJECT_SOURCE_DIR}/test/ros"
    LM_NAV_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")
  add_dependencies(lm_nav_launch_ends_test lm_sim lm_scout lm_follower lm_route_store lm_trial lm_colony_sim)

  # The camera path: a camera experiment equals the headless one, its bag replays bit for bit.
  add_rostest_gtest(lm_nav_camera_test test/ros/camera.test test/ros/test_camera.cpp)
  lm_nav_ros_target(lm_nav_camera_test)
  target_compile_definitions(lm_nav_camera_test PRIVATE LM_NAV_BIN_DIR="$<TARGET_FILE_DIR:lm_sim>"
    LM_NAV_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config" LM_NAV_TEST_DIR="${PROJECT_SOURCE_DIR}/test/ros")
  add_dependencies(lm_nav_camera_test lm_sim lm_scout lm_follower lm_route_store lm_perception lm_trial lm_world)

  # The route store under SIGKILL: a short run of scripts/store_crash_test.sh.
  add_rostest_gtest(lm_nav_store_crash_test test/ros/store_crash.test test/ros/test_store_crash.cpp)
  target_compile_definitions(lm_nav_store_crash_test PRIVATE LM_NAV_BIN_DIR="$<TARGET_FILE_DIR:lm_sim>"
    LM_NAV_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")
  add_dependencies(lm_nav_store_crash_test lm_route_store lm_colony_sim)

  # The colony through ROS, the route store its medium, against the headless colony.
  add_rostest_gtest(lm_nav_colony_test test/ros/colony.test test/ros/test_colony.cpp)
  lm_nav_ros_target(lm_nav_colony_test)
  target_link_libraries(lm_nav_colony_test lm_nav_ros lm_nav_lab)
  add_dependencies(lm_nav_colony_test lm_colony_sim lm_route_store)

  add_rostest_gtest(lm_nav_route_store_test test/ros/route_store.test test/ros/test_route_store.cpp)
  lm_nav_ros_target(lm_nav_route_store_test)
  target_link_libraries(lm_nav_route_store_test lm_nav_ros)
  add_dependencies(lm_nav_route_store_test lm_route_store)

  add_rostest_gtest(lm_nav_node_params_test test/ros/node_params.test test/ros/test_node_params.cpp)
  lm_nav_ros_target(lm_nav_node_params_test)
  target_link_libraries(lm_nav_node_params_test lm_nav_ros)
  target_compile_definitions(lm_nav_node_params_test PRIVATE
    LM_NAV_BIN_DIR="$<TARGET_FILE_DIR:lm_sim>" LM_NAV_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
  add_dependencies(lm_nav_node_params_test lm_sim lm_scout lm_follower lm_perception lm_route_store lm_nav_nodelets
    lm_colony_sim)
endif()
