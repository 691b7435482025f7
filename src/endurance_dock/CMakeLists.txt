cmake_minimum_required(VERSION 3.10)
project(endurance_dock)

add_compile_options(-std=c++17 -Wall -Wextra -Werror)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(catkin REQUIRED COMPONENTS
  actionlib
  cv_bridge
  diagnostic_updater
  dynamic_reconfigure
  endurance_common
  endurance_msgs
  image_transport
  nav_msgs
  nodelet
  pluginlib
  rosbag
  roscpp
  sensor_msgs
  tf2
  tf2_eigen
  tf2_ros
  visualization_msgs
)
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs features2d)

generate_dynamic_reconfigure_options(cfg/LightDetector.cfg)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core ${PROJECT_NAME}_nodelets
  CATKIN_DEPENDS actionlib cv_bridge diagnostic_updater dynamic_reconfigure endurance_common
                 endurance_msgs image_transport nav_msgs nodelet pluginlib rosbag roscpp sensor_msgs
                 tf2 tf2_eigen tf2_ros visualization_msgs
  DEPENDS EIGEN3 OpenCV
)

include_directories(include ${EIGEN3_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})

# ROS-free core: plain C++17 over OpenCV and Eigen.
add_library(${PROJECT_NAME}_core
  src/camera_model.cpp
  src/candidate_extractor.cpp
  src/controllers.cpp
  src/docking_state_machine.cpp
  src/light_tracker.cpp
  src/spiral_planner.cpp
  src/tracker_evaluation.cpp
)
target_link_libraries(${PROJECT_NAME}_core ${OpenCV_LIBRARIES})

# Thin ROS wrappers.
add_library(${PROJECT_NAME}_nodelets src/nodelets/light_detector_nodelet.cpp)
target_include_directories(${PROJECT_NAME}_nodelets SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_nodelets ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_nodelets ${PROJECT_NAME}_gencfg ${catkin_EXPORTED_TARGETS})

# evaluate_tracker: Table I from a bag and hand labels.
add_library(${PROJECT_NAME}_bag_evaluation src/tools/bag_evaluation.cpp)
target_include_directories(${PROJECT_NAME}_bag_evaluation SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_bag_evaluation ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_executable(evaluate_tracker src/tools/evaluate_tracker.cpp)
target_link_libraries(evaluate_tracker ${PROJECT_NAME}_bag_evaluation Boost::program_options)
target_include_directories(evaluate_tracker SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})

# The Dock action server.
add_executable(dock_server src/ros/dock_server_node.cpp)
target_include_directories(dock_server SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(dock_server ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(dock_server ${catkin_EXPORTED_TARGETS})

# send_dock_goal: one Dock goal from the command line.
add_executable(send_dock_goal src/tools/send_dock_goal.cpp)
target_include_directories(send_dock_goal SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(send_dock_goal ${catkin_LIBRARIES} Boost::program_options)
add_dependencies(send_dock_goal ${catkin_EXPORTED_TARGETS})

install(TARGETS dock_server ${PROJECT_NAME}_bag_evaluation ${PROJECT_NAME}_core
  ${PROJECT_NAME}_nodelets evaluate_tracker send_dock_goal
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/
  DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION}
)
install(DIRECTORY config launch
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}
)
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# Benchmark (run by `make bench`, never part of the tests).
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_dock bench/bench_dock.cpp)
  target_include_directories(bench_dock PRIVATE test)
  target_link_libraries(bench_dock ${PROJECT_NAME}_core ${OpenCV_LIBRARIES} benchmark::benchmark)
  install(TARGETS bench_dock RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endif()

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(${PROJECT_NAME}_test_core
    test/test_main.cpp
    test/test_camera_model.cpp
    test/test_candidate_extractor.cpp
    test/test_light_tracker.cpp
    test/test_spiral_planner.cpp
    test/test_tracker_evaluation.cpp
    test/test_controllers.cpp
    test/test_docking_state_machine.cpp
  )
  if(TARGET ${PROJECT_NAME}_test_core)
    target_link_libraries(${PROJECT_NAME}_test_core ${PROJECT_NAME}_core ${OpenCV_LIBRARIES})
  endif()
  # Nodes: the detector nodelet and the Dock action server under rostest.
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  roslaunch_add_file_check(launch)
  add_rostest_gtest(test_dock_nodes test/dock_nodes.test test/test_dock_nodes.cpp)
  target_include_directories(test_dock_nodes SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_dock_nodes ${catkin_LIBRARIES} ${OpenCV_LIBRARIES})
  add_dependencies(test_dock_nodes ${catkin_EXPORTED_TARGETS})
  # Ascents through the full vehicle dynamics (lake_sim + controller + simulated camera):
  # endurance_system_tests' dock_ascent_dynamics.test.
  # evaluate_tracker on a bag written by the test (rosbag writes without a master).
  catkin_add_gtest(${PROJECT_NAME}_test_evaluate_tracker
    test/test_main.cpp
    test/test_evaluate_tracker.cpp
  )
  if(TARGET ${PROJECT_NAME}_test_evaluate_tracker)
    target_include_directories(${PROJECT_NAME}_test_evaluate_tracker SYSTEM PRIVATE
      ${catkin_INCLUDE_DIRS})
    target_link_libraries(${PROJECT_NAME}_test_evaluate_tracker ${PROJECT_NAME}_bag_evaluation
      ${catkin_LIBRARIES})
  endif()
endif()
