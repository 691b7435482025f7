cmake_minimum_required(VERSION 3.10)
project(endurance_mission)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS roscpp nodelet endurance_msgs nav_msgs geometry_msgs tf2 tf2_ros)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES endurance_mission_core
  CATKIN_DEPENDS roscpp nodelet endurance_msgs nav_msgs geometry_msgs tf2 tf2_ros
  DEPENDS EIGEN3 YAML_CPP
)

include_directories(include ${EIGEN3_INCLUDE_DIR})
include_directories(SYSTEM ${catkin_INCLUDE_DIRS})

# ROS-free core: thrust allocation, controller, vehicle model loader.
add_library(endurance_mission_core
  src/thrust_allocator.cpp
  src/vehicle_controller.cpp
  src/vehicle_config.cpp
)
target_link_libraries(endurance_mission_core yaml-cpp)

add_library(endurance_mission_nodelets src/vehicle_controller_nodelet.cpp)
target_link_libraries(endurance_mission_nodelets endurance_mission_core ${catkin_LIBRARIES})
add_dependencies(endurance_mission_nodelets ${catkin_EXPORTED_TARGETS})

add_executable(frame_publisher src/frame_publisher.cpp)
target_link_libraries(frame_publisher ${catkin_LIBRARIES})

install(TARGETS endurance_mission_core endurance_mission_nodelets frame_publisher
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY urdf DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_controller test/test_controller.cpp
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_controller PRIVATE
    ENDURANCE_VEHICLE_YAML="${CMAKE_CURRENT_SOURCE_DIR}/../../config/vehicle.yaml")
  target_link_libraries(test_controller endurance_mission_core)
endif()
