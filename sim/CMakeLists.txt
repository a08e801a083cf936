# The simulator layer: world, robot, people, sensors, perception, metrics and
# rendering.  Uses framework/ (obstacle types, YAML helpers, geometry) and
# agents/ (ORCA people).
# PCL is included by lidar.cc, lidar_detector.cc and simulator.cc only.
mpteb_add_library(sim
  SOURCES
    assignment.cc
    camera.cc
    detection.cc
    lidar.cc
    lidar_detector.cc
    metrics.cc
    occupancy_map.cc
    people.cc
    perception.cc
    perception_quality.cc
    recording.cc
    figure.cc
    render.cc
    robot.cc
    route_planner.cc
    scenario.cc
    simulator.cc
    tracker.cc
    world.cc
    yaml_helpers.cc
  HEADERS
    assignment.h
    body.h
    camera.h
    detection.h
    lidar.h
    lidar_detector.h
    metrics.h
    occupancy_map.h
    people.h
    perception.h
    perception_quality.h
    recording.h
    figure.h
    render.h
    robot.h
    route_planner.h
    scenario.h
    simulator.h
    tracker.h
    world.h
    yaml_helpers.h
  PUBLIC_DEPS
    mpteb::framework
    mpteb::agents
    opencv_core
    # pcl::PointCloud<pcl::PointXYZ> is in the LiDAR's public interface.
    pcl_common
  PRIVATE_DEPS
    opencv_imgproc
    opencv_imgcodecs
    opencv_videoio
    pcl_segmentation
    pcl_search
    pcl_kdtree
)
# Where data/eth_ucy is found for replays unless MPTEB_DATA_DIR says
# (sim/recording.h DataDirectory).
target_compile_definitions(mpteb_sim PRIVATE
  MPTEB_SIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
