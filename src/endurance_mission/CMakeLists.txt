cmake_minimum_required(VERSION 3.10)
project(endurance_mission)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS actionlib diagnostic_updater endurance_common
  endurance_msgs geometry_msgs nav_msgs nodelet roscpp sensor_msgs std_msgs std_srvs tf2 tf2_ros
  visualization_msgs)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
# The operator panel only: found apart, so that rviz and Qt stay out of ${catkin_LIBRARIES} and off
# the vehicle's nodes.
find_package(rviz REQUIRED)
find_package(pluginlib REQUIRED)
find_package(Qt5 REQUIRED COMPONENTS Widgets)
find_package(Threads REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
  CATKIN_DEPENDS actionlib diagnostic_updater endurance_common endurance_msgs geometry_msgs
    nav_msgs nodelet roscpp sensor_msgs std_msgs std_srvs tf2 tf2_ros visualization_msgs
  DEPENDS EIGEN3 YAML_CPP
)

include_directories(include)
include_directories(SYSTEM ${EIGEN3_INCLUDE_DIR})
include_directories(SYSTEM ${catkin_INCLUDE_DIRS})

# ROS-free core: thrust allocation, controller, vehicle model loader, the mission executive's state
# machine, plan, survey map, envelope, setpoint watchdog, ice-pick detector, energy model and
# guidance.
add_library(${PROJECT_NAME}_core
  src/directive_guidance.cpp
  src/energy.cpp
  src/envelope_params.cpp
  src/executive.cpp
  src/ice_pick.cpp
  src/mission_plan.cpp
  src/setpoint_watchdog.cpp
  src/survey_map.cpp
  src/thrust_allocator.cpp
  src/vehicle_config.cpp
  src/vehicle_controller.cpp
  src/waypoint_follower.cpp
)
target_link_libraries(${PROJECT_NAME}_core yaml-cpp)

add_library(${PROJECT_NAME}_nodelets
  src/executive_nodelet.cpp
  src/ice_pick_nodelet.cpp
  src/setpoint_watchdog_nodelet.cpp
  src/vehicle_controller_nodelet.cpp)
target_link_libraries(${PROJECT_NAME}_nodelets ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_nodelets ${catkin_EXPORTED_TARGETS})

add_executable(frame_publisher src/frame_publisher.cpp)
target_link_libraries(frame_publisher ${catkin_LIBRARIES})

add_executable(scripted_path src/scripted_path_node.cpp)
target_link_libraries(scripted_path ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(scripted_path ${catkin_EXPORTED_TARGETS})

# The operator's rviz panel (endurance_mission/MissionPanel): what it shows and which requests it
# offers (ROS-free, Qt-free, tested alone), and the panel itself.
add_library(${PROJECT_NAME}_panel_core src/rviz/async_requests.cpp src/rviz/panel_view.cpp)
target_link_libraries(${PROJECT_NAME}_panel_core Threads::Threads)
add_library(${PROJECT_NAME}_rviz
  include/${PROJECT_NAME}/rviz/mission_panel.h
  src/rviz/mission_panel.cpp
  src/rviz/trigger_call.cpp
)
set_target_properties(${PROJECT_NAME}_rviz PROPERTIES AUTOMOC ON)
target_include_directories(${PROJECT_NAME}_rviz SYSTEM PRIVATE ${rviz_INCLUDE_DIRS}
  ${pluginlib_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_rviz ${PROJECT_NAME}_panel_core ${rviz_LIBRARIES}
  ${pluginlib_LIBRARIES} ${catkin_LIBRARIES} Qt5::Widgets)
add_dependencies(${PROJECT_NAME}_rviz ${catkin_EXPORTED_TARGETS})

install(TARGETS ${PROJECT_NAME}_core ${PROJECT_NAME}_nodelets ${PROJECT_NAME}_panel_core
  ${PROJECT_NAME}_rviz frame_publisher scripted_path
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY urdf DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
# The stack's use-case launch files, its YAML files and the operator views live at the workspace
# root (launch/, config/, rviz/); this package links them (config -> ../../config, ...), so that
# `roslaunch endurance_mission sim.launch` and $(find endurance_mission)/config work in devel, and
# installs their contents side by side, so that their $(dirname)/../config paths hold in the
# install space as in the source tree.
# install() would copy the links themselves, so their targets are installed; catkin_lint cannot
# follow REALPATH and reads the directory as '/', hence the pragma for this one line.
foreach(dir config launch rviz)
  get_filename_component(target ${CMAKE_CURRENT_SOURCE_DIR}/${dir} REALPATH)
  #catkin_lint: ignore_once external_directory
  install(DIRECTORY ${target}/ DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/${dir})
endforeach()
install(FILES nodelet_plugins.xml rviz_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
catkin_install_python(PROGRAMS scripts/mission_monitor scripts/report
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_controller test/test_controller.cpp test/test_main.cpp
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_controller PRIVATE
    ENDURANCE_VEHICLE_YAML="${CMAKE_CURRENT_SOURCE_DIR}/../../config/vehicle.yaml")
  target_link_libraries(test_controller ${PROJECT_NAME}_core)
  catkin_add_gtest(test_waypoint_follower test/test_waypoint_follower.cpp test/test_main.cpp)
  target_link_libraries(test_waypoint_follower ${PROJECT_NAME}_core)
  catkin_add_gtest(test_mission_plan test/test_mission_plan.cpp)
  target_link_libraries(test_mission_plan ${PROJECT_NAME}_core)
  catkin_add_gtest(test_executive test/test_executive.cpp)
  target_link_libraries(test_executive ${PROJECT_NAME}_core)
  catkin_add_gtest(test_ice_pick test/test_ice_pick.cpp)
  target_link_libraries(test_ice_pick ${PROJECT_NAME}_core)
  catkin_add_gtest(test_energy test/test_energy.cpp test/test_main.cpp)
  target_link_libraries(test_energy ${PROJECT_NAME}_core)
  catkin_add_gtest(test_directive_guidance test/test_directive_guidance.cpp
    test/test_main.cpp)
  target_link_libraries(test_directive_guidance ${PROJECT_NAME}_core)
  # The survey map on synthetic grids and on the shipped lake (the simulator's world file).
  catkin_add_gtest(test_survey_map test/test_survey_map.cpp test/test_main.cpp)
  target_compile_definitions(test_survey_map PRIVATE
    ENDURANCE_WORLD_YAML="${CMAKE_CURRENT_SOURCE_DIR}/../../config/lake/west_lake_bonney.yaml")
  target_link_libraries(test_survey_map ${PROJECT_NAME}_core)
  # Every mission file in config/missions/ against the shipped lake, envelope and vehicle.
  catkin_add_gtest(test_shipped_missions test/test_shipped_missions.cpp test/test_main.cpp)
  target_compile_definitions(test_shipped_missions PRIVATE
    ENDURANCE_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../config")
  target_link_libraries(test_shipped_missions ${PROJECT_NAME}_core)
  catkin_add_gtest(test_panel_view test/test_panel_view.cpp)
  target_link_libraries(test_panel_view ${PROJECT_NAME}_panel_core)
  # The setpoint watchdog's rules and the envelope of config/mission_envelope.yaml.
  catkin_add_gtest(test_setpoint_watchdog test/test_setpoint_watchdog.cpp test/test_main.cpp)
  target_compile_definitions(test_setpoint_watchdog PRIVATE
    ENDURANCE_WORLD_YAML="${CMAKE_CURRENT_SOURCE_DIR}/../../config/lake/west_lake_bonney.yaml"
    ENDURANCE_ENVELOPE_YAML="${CMAKE_CURRENT_SOURCE_DIR}/../../config/mission_envelope.yaml")
  target_link_libraries(test_setpoint_watchdog ${PROJECT_NAME}_core)

  # The controller nodelet with an out-of-range parameter: its loader exits non-zero naming it;
  # with a valid start, an unknown key is warned about.
  find_package(rostest REQUIRED)
  add_rostest(test/controller_bad_parameter.test)
  # Each class of bad mission file refused by the executive with the field named.
  add_rostest(test/executive_bad_mission.test)
  # The operator panel's service call against a Trigger server that answers, and one that does not.
  add_rostest_gtest(test_panel_trigger_call test/panel_trigger_call.test
    test/test_panel_trigger_call.cpp)
  target_link_libraries(test_panel_trigger_call ${PROJECT_NAME}_rviz ${catkin_LIBRARIES})
  # The setpoint watchdog nodelet between a scripted setpoint stream and cmd/velocity_checked (no
  # executive, no simulator), and its refusal of a bad parameter.
  add_rostest(test/setpoint_watchdog.test)
  # The post-mission report on a mission excerpt: every figure, its numbers against nav_replay's
  # and export_profiles', a bag cut in the middle, a bag without some topics.
  add_rostest(test/report.test)
endif()
