cmake_minimum_required(VERSION 3.10)
project(endurance_system_tests)

find_package(catkin REQUIRED)
catkin_package()

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  # This package lives in the repository's top-level test/ directory (src/endurance_system_tests
  # links here); the launch files it checks live in the top-level launch/ directory.
  get_filename_component(_test_dir ${CMAKE_CURRENT_SOURCE_DIR} REALPATH)
  get_filename_component(_tests_dir ${_test_dir} DIRECTORY)
  get_filename_component(_repo_root ${_tests_dir} DIRECTORY)
  file(GLOB _launch_files ${_repo_root}/launch/*.launch)
  foreach(_f ${_launch_files})
    roslaunch_add_file_check(${_f} USE_TEST_DEPENDENCIES)
  endforeach()

  add_rostest(launch/sim_bringup.test)
  add_rostest(launch/overview_screenshot.test)
endif()
