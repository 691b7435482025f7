cmake_minimum_required(VERSION 3.10)
project(endurance_system_tests)

find_package(catkin REQUIRED)
catkin_package()

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # Every launch file of the repository's launch/ directory is parse-checked by launch_files.test
  # (roslaunch_add_file_check needs its files inside a package directory); the packages check
  # their own launch files with roslaunch_add_file_check.
  add_rostest(launch/launch_files.test)
  add_rostest(launch/sim_bringup.test)
  add_rostest(launch/sim_navigation.test)
  add_rostest(launch/overview_screenshot.test)
  add_rostest(launch/melt_hole_approach_screenshot.test)
endif()
