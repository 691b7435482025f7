cmake_minimum_required(VERSION 3.10)
project(endurance_sonde)

add_compile_options(-std=c++17 -Wall -Wextra -Werror)

find_package(catkin REQUIRED)
find_package(benchmark QUIET)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
)

include_directories(include)

# ROS-free core: spool kinematics, S-curves, height estimator, binning, profiler state machine.
add_library(${PROJECT_NAME}_core
  src/height_estimator.cpp
  src/profile_binner.cpp
  src/profiler.cpp
  src/s_curve.cpp
  src/spool_kinematics.cpp
)

install(TARGETS ${PROJECT_NAME}_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_sonde_core
    test/test_height_estimator.cpp
    test/test_main.cpp
    test/test_profile_binner.cpp
    test/test_s_curve.cpp
    test/test_spool_kinematics.cpp
  )
  target_link_libraries(test_sonde_core ${PROJECT_NAME}_core)
endif()
