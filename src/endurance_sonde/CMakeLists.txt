cmake_minimum_required(VERSION 3.10)
project(endurance_sonde)

add_compile_options(-std=c++17 -Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS
  actionlib
  diagnostic_updater
  endurance_common
  endurance_msgs
  geometry_msgs
  nav_msgs
  nodelet
  pluginlib
  roscpp
  sensor_msgs
  std_msgs
  tf2_ros
  visualization_msgs
)
find_package(benchmark QUIET)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_cast_sim ${PROJECT_NAME}_core
  CATKIN_DEPENDS
    actionlib
    diagnostic_updater
    endurance_common
    endurance_msgs
    geometry_msgs
    nav_msgs
    nodelet
    roscpp
    sensor_msgs
    std_msgs
    tf2_ros
    visualization_msgs
)

include_directories(include ${catkin_INCLUDE_DIRS})

# ROS-free core: spool kinematics, S-curves, height estimator, binning, profiler state machine and
# its safety detectors.
add_library(${PROJECT_NAME}_core
  src/height_estimator.cpp
  src/profile_binner.cpp
  src/profiler.cpp
  src/s_curve.cpp
  src/safety_detectors.cpp
  src/spool_kinematics.cpp
)

# ROS-free physical cast plant (winch servo, hanging sonde, lake bottom, altimeter) and the
# harness that runs the profiler against it. Kept apart from the core: the plant is not the
# controller's business.
add_library(${PROJECT_NAME}_cast_sim
  src/cast_plant.cpp
  src/cast_runner.cpp
)
target_link_libraries(${PROJECT_NAME}_cast_sim ${PROJECT_NAME}_core)

# Thin ROS wrapper (action server, manual service; parameters; tf and markers) as a nodelet and as a
# node.
add_library(${PROJECT_NAME}_ros
  src/profiler_markers.cpp
  src/profiler_params.cpp
  src/profiler_ros.cpp
)
target_link_libraries(${PROJECT_NAME}_ros ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_ros ${catkin_EXPORTED_TARGETS})

add_library(${PROJECT_NAME}_nodelet src/profiler_nodelet.cpp)
target_link_libraries(${PROJECT_NAME}_nodelet ${PROJECT_NAME}_ros ${catkin_LIBRARIES})

add_executable(profiler_node src/profiler_node.cpp)
target_link_libraries(profiler_node ${PROJECT_NAME}_ros ${catkin_LIBRARIES})

catkin_install_python(PROGRAMS scripts/export_profiles
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(benchmark_FOUND)
  add_executable(bench_sonde bench/bench_sonde.cpp)
  target_link_libraries(bench_sonde ${PROJECT_NAME}_cast_sim ${PROJECT_NAME}_core
                        benchmark::benchmark)
  install(TARGETS bench_sonde RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endif()

install(TARGETS ${PROJECT_NAME}_cast_sim ${PROJECT_NAME}_core ${PROJECT_NAME}_nodelet ${PROJECT_NAME}_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(TARGETS profiler_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_sonde_core
    test/test_height_estimator.cpp
    test/test_main.cpp
    test/test_profile_binner.cpp
    test/test_profiler.cpp
    test/test_real_ctd.cpp
    test/test_s_curve.cpp
    test/test_safety_detectors.cpp
    test/test_spool_kinematics.cpp
  )
  target_link_libraries(test_sonde_core ${PROJECT_NAME}_core)
  target_compile_definitions(test_sonde_core PRIVATE TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test/data")
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  add_rostest(test/export_profiles.test)
  add_rostest(test/profiler_bad_parameter.test)
  add_rostest(test/profiler_node.test)
  roslaunch_add_file_check(launch)
  catkin_add_gtest(test_cast_sim test/test_cast_sim.cpp test/test_main.cpp)
  target_link_libraries(test_cast_sim ${PROJECT_NAME}_cast_sim ${PROJECT_NAME}_core)
endif()
