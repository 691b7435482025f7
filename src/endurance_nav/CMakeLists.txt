cmake_minimum_required(VERSION 3.10)
project(endurance_nav)

add_compile_options(-std=c++17 -Wall -Wextra -Werror)
if(NOT CMAKE_BUILD_TYPE)
  # The filter's predict step is the hot path of replays and benchmarks.
  set(CMAKE_BUILD_TYPE Release)
endif()

set(ROS_DEPS
  diagnostic_msgs
  diagnostic_updater
  endurance_common
  endurance_msgs
  geometry_msgs
  nav_msgs
  nodelet
  pluginlib
  rosbag
  roscpp
  sensor_msgs
  tf2
  tf2_eigen
  tf2_msgs
  tf2_ros
)
find_package(catkin REQUIRED COMPONENTS ${ROS_DEPS})
find_package(Eigen3 REQUIRED)
# Geometry (USBL masks) and math (chi-square quantiles) in the core are header-only; nav_replay
# parses its options with program_options. No public header includes Boost.
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(PkgConfig REQUIRED)
pkg_check_modules(YAML_CPP REQUIRED yaml-cpp)
find_package(benchmark QUIET)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core ${PROJECT_NAME}_ros
  CATKIN_DEPENDS ${ROS_DEPS}
  DEPENDS EIGEN3
)

include_directories(include SYSTEM ${EIGEN3_INCLUDE_DIRS} ${Boost_INCLUDE_DIRS} ${catkin_INCLUDE_DIRS})

# ROS-free core: no ROS header anywhere in these sources (endurance_common/params.h is ROS-free).
add_library(${PROJECT_NAME}_core
  src/checkpoint.cpp
  src/depth_fusion.cpp
  src/nav_filter.cpp
  src/odom_filter.cpp
  src/usbl_aiding.cpp
  src/usbl_geometry.cpp
  src/usbl_model.cpp
  src/water_density.cpp
)

# ROS wrappers: message conversions, parameters, bag replay; the nodelet; the replay tool.
add_library(${PROJECT_NAME}_ros
  src/ros/params.cpp
  src/ros/replay.cpp
  src/ros/ros_interface.cpp
)
target_include_directories(${PROJECT_NAME}_ros SYSTEM PRIVATE ${YAML_CPP_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_ros ${PROJECT_NAME}_core ${catkin_LIBRARIES} ${YAML_CPP_LIBRARIES})
add_dependencies(${PROJECT_NAME}_ros ${catkin_EXPORTED_TARGETS})

add_library(${PROJECT_NAME}_nodelet src/ros/nav_filter_nodelet.cpp)
target_link_libraries(${PROJECT_NAME}_nodelet ${PROJECT_NAME}_ros ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_nodelet ${catkin_EXPORTED_TARGETS})

# The filter in a process of its own (launch/navigation.launch), for crash isolation.
add_executable(nav_filter_node src/ros/nav_filter_node.cpp)
target_link_libraries(nav_filter_node ${catkin_LIBRARIES})
add_dependencies(nav_filter_node ${PROJECT_NAME}_nodelet)

add_executable(nav_replay tools/nav_replay.cpp)
target_link_libraries(nav_replay ${PROJECT_NAME}_ros ${Boost_PROGRAM_OPTIONS_LIBRARY})

# Test and benchmark support, not part of the package's libraries (static, neither exported nor
# installed; sources and headers under test/support): synthetic missions (truth + sensor error
# models) for the core's gtests and its Monte-Carlo bench, and their bags for the replay
# regression, the rostest and the replay bench.
add_library(${PROJECT_NAME}_synthetic STATIC test/support/synthetic_mission.cpp)
target_include_directories(${PROJECT_NAME}_synthetic PUBLIC test/support/include)
target_link_libraries(${PROJECT_NAME}_synthetic ${PROJECT_NAME}_core)
add_library(${PROJECT_NAME}_synthetic_bag STATIC test/support/synthetic_bag.cpp)
target_link_libraries(${PROJECT_NAME}_synthetic_bag ${PROJECT_NAME}_synthetic ${PROJECT_NAME}_ros)
add_dependencies(${PROJECT_NAME}_synthetic_bag ${catkin_EXPORTED_TARGETS})

install(TARGETS ${PROJECT_NAME}_core ${PROJECT_NAME}_nodelet ${PROJECT_NAME}_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(TARGETS nav_filter_node nav_replay RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/
  DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION}
)
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(benchmark_FOUND)
  add_executable(bench_nav bench/bench_nav.cpp)
  target_link_libraries(bench_nav ${PROJECT_NAME}_core benchmark::benchmark)
  install(TARGETS bench_nav RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endif()
# Core-level Monte-Carlo of the navigation figures (plain executable, prints BENCH lines).
add_executable(bench_nav_monte_carlo bench/bench_nav_monte_carlo.cpp)
target_link_libraries(bench_nav_monte_carlo ${PROJECT_NAME}_synthetic)
add_executable(bench_nav_replay bench/bench_nav_replay.cpp)
target_link_libraries(bench_nav_replay ${PROJECT_NAME}_synthetic_bag)
add_dependencies(bench_nav_replay ${catkin_EXPORTED_TARGETS})
install(TARGETS bench_nav_monte_carlo bench_nav_replay
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(${PROJECT_NAME}_core_test
    test/test_checkpoint.cpp
    test/test_depth_fusion.cpp
    test/test_main.cpp
    test/test_nav_filter.cpp
    test/test_odom_filter.cpp
    test/test_usbl_aiding.cpp
    test/test_water_density.cpp
  )
  if(TARGET ${PROJECT_NAME}_core_test)
    target_link_libraries(${PROJECT_NAME}_core_test ${PROJECT_NAME}_synthetic)
  endif()
  # Bag regression through the replay reader (rosbag API, no roscore).
  catkin_add_gtest(${PROJECT_NAME}_replay_test test/test_main.cpp test/test_params.cpp
    test/test_replay.cpp)
  if(TARGET ${PROJECT_NAME}_replay_test)
    target_link_libraries(${PROJECT_NAME}_replay_test ${PROJECT_NAME}_synthetic_bag)
    target_compile_definitions(${PROJECT_NAME}_replay_test PRIVATE
      TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test/data"
      NAV_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/config")
    add_dependencies(${PROJECT_NAME}_replay_test ${catkin_EXPORTED_TARGETS})
  endif()
  # The nodelet in a manager, fed through its topics.
  find_package(rostest REQUIRED)
  add_rostest_gtest(nav_filter_nodelet_test test/rostest/nav_filter_nodelet.test
    test/rostest/test_nav_filter_nodelet.cpp)
  target_link_libraries(nav_filter_nodelet_test ${PROJECT_NAME}_synthetic_bag ${catkin_LIBRARIES})
  add_dependencies(nav_filter_nodelet_test ${PROJECT_NAME}_nodelet ${catkin_EXPORTED_TARGETS})
endif()
