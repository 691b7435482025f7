cmake_minimum_required(VERSION 3.10)
project(endurance_common)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS diagnostic_msgs roscpp)

# Header-only: params.h (ROS-free) and ros_params.h (its parameter-server adaptor).
catkin_package(
  INCLUDE_DIRS include
  CATKIN_DEPENDS diagnostic_msgs roscpp
)

install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  include_directories(include)
  # The ROS-free reader alone, no roscore.
  catkin_add_gtest(test_params test/test_params.cpp)
endif()
