cmake_minimum_required(VERSION 3.10)
project(endurance_sim)

add_compile_options(-std=c++17 -Wall -Wextra -Werror)
# The physics runs as fast as the CPU allows in tests and `make run`; Eigen needs the optimiser.
if(NOT CMAKE_BUILD_TYPE)
  add_compile_options(-O2)
endif()

find_package(catkin REQUIRED COMPONENTS
  endurance_common
  endurance_msgs
  geometry_msgs
  nav_msgs
  roscpp
  rosgraph_msgs
  sensor_msgs
  std_msgs
  tf2
  tf2_eigen
  tf2_ros
  topic_tools
  visualization_msgs
)
# Device emulators reuse endurance_driver's ROS-free protocol encoders (the one cross-package
# include DESIGN.md allows), so a protocol is written once.
find_package(endurance_driver REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(benchmark QUIET)
find_package(Boost REQUIRED COMPONENTS program_options)
pkg_check_modules(YAML_CPP REQUIRED yaml-cpp)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core ${PROJECT_NAME}_emulators
  CATKIN_DEPENDS endurance_common endurance_msgs geometry_msgs nav_msgs roscpp rosgraph_msgs
                 sensor_msgs std_msgs tf2 tf2_eigen tf2_ros topic_tools visualization_msgs
  DEPENDS EIGEN3 OpenCV
)

include_directories(include ${EIGEN3_INCLUDE_DIRS} ${YAML_CPP_INCLUDE_DIRS}
  ${endurance_driver_INCLUDE_DIRS})

# ROS-free core: lake world, vehicle model and dynamics, contacts, display meshes. No ROS header.
add_library(${PROJECT_NAME}_core
  src/bathymetry_grid.cpp
  src/contact_model.cpp
  src/lag_pacer.cpp
  src/lake_world.cpp
  src/simulator.cpp
  src/vehicle_dynamics.cpp
  src/vehicle_model.cpp
  src/water_column.cpp
  src/world_mesh.cpp
  src/yaml_field.cpp
)
# endurance_common/params.h (ROS-free) checks the config ranges; it is found on the catkin include
# path, and the core still includes no ROS header.
target_include_directories(${PROJECT_NAME}_core SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_core ${YAML_CPP_LIBRARIES})

# Thin ROS wrapper: the lake_sim node (owns /clock).
add_executable(lake_sim src/ros/lake_sim_node.cpp src/ros/lake_sim_ros.cpp)
target_include_directories(lake_sim PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(lake_sim ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(lake_sim ${catkin_EXPORTED_TARGETS})

# ROS-free device models (error models + protocol frames) and loopback sockets.
add_library(${PROJECT_NAME}_emulators
  src/emulators/emulator_config.cpp
  src/emulators/model_ahrs.cpp
  src/emulators/model_altimeter_sonde.cpp
  src/emulators/model_depth.cpp
  src/emulators/model_dvl.cpp
  src/emulators/model_sonar.cpp
  src/emulators/model_spooler.cpp
  src/emulators/model_usbl.cpp
  src/emulators/sample_clock.cpp
  src/emulators/socket_server.cpp
  src/emulators/specific_force.cpp
)
if(TARGET endurance_driver_core)
  set(ENDURANCE_DRIVER_CORE endurance_driver_core)
else()
  set(ENDURANCE_DRIVER_CORE ${endurance_driver_LIBRARIES})
  list(FILTER ENDURANCE_DRIVER_CORE INCLUDE REGEX "endurance_driver_core")
endif()
target_link_libraries(${PROJECT_NAME}_emulators ${PROJECT_NAME}_core ${ENDURANCE_DRIVER_CORE})

add_executable(device_emulators src/ros/device_emulators_node.cpp)
target_include_directories(device_emulators PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(device_emulators ${PROJECT_NAME}_emulators ${catkin_LIBRARIES})
add_dependencies(device_emulators ${catkin_EXPORTED_TARGETS})

if(benchmark_FOUND)
  add_executable(bench_lake_sim bench/bench_lake_sim.cpp)
  target_compile_definitions(bench_lake_sim PRIVATE
    LAKE_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../config")
  target_link_libraries(bench_lake_sim ${PROJECT_NAME}_core benchmark::benchmark)
  install(TARGETS bench_lake_sim RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endif()

if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/cmake/camera.cmake")
  include(cmake/camera.cmake)
endif()
include(cmake/bottom_camera.cmake)

install(TARGETS ${PROJECT_NAME}_core ${PROJECT_NAME}_emulators
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(TARGETS device_emulators lake_sim RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY data launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
catkin_install_python(PROGRAMS scripts/generate_lake.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  roslaunch_add_file_check(launch/device_emulators.launch)
  roslaunch_add_file_check(launch/lake_sim.launch)
  catkin_add_gtest(test_${PROJECT_NAME}_core
    test/test_main.cpp
    test/test_lake_world.cpp
    test/test_world_errors.cpp
    test/test_dynamics.cpp
    test/test_world_mesh.cpp
    test/test_lag_pacer.cpp
  )
  target_compile_definitions(test_${PROJECT_NAME}_core PRIVATE
    LAKE_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../config")
  target_link_libraries(test_${PROJECT_NAME}_core ${PROJECT_NAME}_core)

  catkin_add_gtest(test_${PROJECT_NAME}_emulators test/test_main.cpp test/test_emulators.cpp)
  target_compile_definitions(test_${PROJECT_NAME}_emulators PRIVATE
    LAKE_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../config")
  target_link_libraries(test_${PROJECT_NAME}_emulators ${PROJECT_NAME}_emulators)

  # Sonde-side emulators: winch drive on the sim clock, hanging sonde, altimeter.
  catkin_add_gtest(test_${PROJECT_NAME}_sonde_emulators
    test/test_main.cpp
    test/test_sonde_emulators.cpp
  )
  target_compile_definitions(test_${PROJECT_NAME}_sonde_emulators PRIVATE
    LAKE_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../config")
  target_link_libraries(test_${PROJECT_NAME}_sonde_emulators ${PROJECT_NAME}_emulators)

  # Ping360 sonar emulator: ray caster against the world, pings decoded by the driver's parser.
  catkin_add_gtest(test_${PROJECT_NAME}_sonar test/test_main.cpp test/test_sonar_emulator.cpp)
  target_compile_definitions(test_${PROJECT_NAME}_sonar PRIVATE
    LAKE_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../config")
  target_link_libraries(test_${PROJECT_NAME}_sonar ${PROJECT_NAME}_emulators)

  add_rostest(test/lake_sim.test)
  add_rostest(test/lake_sim_bad_world.test)
  add_rostest(test/device_emulators.test)
endif()
