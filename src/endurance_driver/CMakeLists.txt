cmake_minimum_required(VERSION 3.10)
project(endurance_driver)

add_compile_options(-std=c++17 -Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS
  camera_info_manager
  cv_bridge
  diagnostic_updater
  endurance_common
  endurance_msgs
  geometry_msgs
  image_transport
  nodelet
  pluginlib
  rosbag
  roscpp
  sensor_msgs
)
find_package(Boost REQUIRED COMPONENTS system)
find_package(OpenCV REQUIRED COMPONENTS core videoio)
find_package(benchmark QUIET)
find_package(nlohmann_json 3 REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_conversions ${PROJECT_NAME}_core ${PROJECT_NAME}_nodelets
  CATKIN_DEPENDS camera_info_manager cv_bridge diagnostic_updater endurance_common endurance_msgs
    geometry_msgs
    image_transport nodelet pluginlib rosbag roscpp sensor_msgs
  DEPENDS Boost
)

include_directories(include ${Boost_INCLUDE_DIRS})

# ROS-free core: protocol parsers/encoders and byte transports. No ROS header in here.
add_library(${PROJECT_NAME}_core
  src/camera_source.cpp
  src/clock_mapper.cpp
  src/copley_scheduler.cpp
  src/protocol/ascii_util.cpp
  src/protocol/copley.cpp
  src/protocol/line_framer.cpp
  src/protocol/mip.cpp
  src/protocol/pa500.cpp
  src/protocol/paroscientific.cpp
  src/protocol/pd0_beams.cpp
  src/protocol/pd0_decode.cpp
  src/protocol/pd0_encode.cpp
  src/protocol/pd0_stream.cpp
  src/protocol/ping360.cpp
  src/protocol/psimssb.cpp
  src/protocol/sonde.cpp
  src/transport/file_transport.cpp
  src/transport/serial_transport.cpp
  src/transport/tcp_transport.cpp
  src/transport/transport.cpp
  src/transport/udp_transport.cpp
  src/transport/uri.cpp
)
target_link_libraries(${PROJECT_NAME}_core ${Boost_LIBRARIES})

# Decoded records -> ROS messages (no node): used by the nodelets and by node-free consumers.
add_library(${PROJECT_NAME}_conversions src/conversions.cpp)
target_include_directories(${PROJECT_NAME}_conversions SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_conversions ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_conversions ${catkin_EXPORTED_TARGETS})

# Thin ROS wrappers: one nodelet per device over the core.
add_library(${PROJECT_NAME}_nodelets
  src/nodelets/ahrs_nodelet.cpp
  src/nodelets/altimeter_nodelet.cpp
  src/nodelets/camera_nodelet.cpp
  src/nodelets/depth_nodelet.cpp
  src/nodelets/driver_nodelet.cpp
  src/nodelets/dvl_nodelet.cpp
  src/nodelets/sonar_nodelet.cpp
  src/nodelets/sonde_nodelet.cpp
  src/nodelets/spooler_nodelet.cpp
  src/nodelets/usbl_nodelet.cpp
)
target_include_directories(${PROJECT_NAME}_nodelets SYSTEM PRIVATE ${catkin_INCLUDE_DIRS}
  ${OpenCV_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_nodelets ${PROJECT_NAME}_conversions ${PROJECT_NAME}_core
  ${catkin_LIBRARIES}
  ${OpenCV_LIBRARIES})
add_dependencies(${PROJECT_NAME}_nodelets ${catkin_EXPORTED_TARGETS})

# JSON front end of endurance_decode: the tool's own library (nlohmann-json), not in the core.
add_library(endurance_decode_json STATIC tools/json_decoder.cpp)
target_include_directories(endurance_decode_json PUBLIC tools)
target_link_libraries(endurance_decode_json ${PROJECT_NAME}_core nlohmann_json::nlohmann_json)

add_executable(endurance_decode tools/endurance_decode.cpp)
target_include_directories(endurance_decode SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(endurance_decode endurance_decode_json ${catkin_LIBRARIES})
add_dependencies(endurance_decode ${catkin_EXPORTED_TARGETS})

if(benchmark_FOUND)
  add_executable(bench_parsers bench/bench_parsers.cpp)
  target_link_libraries(bench_parsers ${PROJECT_NAME}_core benchmark::benchmark)
  install(TARGETS bench_parsers RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endif()

install(TARGETS ${PROJECT_NAME}_conversions ${PROJECT_NAME}_core ${PROJECT_NAME}_nodelets
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(TARGETS endurance_decode RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(PROGRAMS fuzz/run_fuzz.sh DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(yaml-cpp REQUIRED)
  catkin_add_gtest(test_protocols
    test/test_camera_source.cpp
    test/test_main.cpp
    test/test_mip.cpp
    test/test_pd0.cpp
    test/test_paro.cpp
    test/test_psimssb.cpp
    test/test_pa500.cpp
    test/test_ping360.cpp
    test/test_sonde.cpp
    test/test_copley.cpp
  )
  target_compile_definitions(test_protocols PRIVATE
    TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test/data")
  target_link_libraries(test_protocols ${PROJECT_NAME}_core yaml-cpp)

  catkin_add_gtest(test_json_decoder test/test_main.cpp test/test_json_decoder.cpp)
  target_compile_definitions(test_json_decoder PRIVATE
    TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test/data")
  target_link_libraries(test_json_decoder endurance_decode_json)

  catkin_add_gtest(test_conversions test/test_main.cpp test/test_conversions.cpp)
  target_compile_definitions(test_conversions PRIVATE
    TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test/data")
  target_include_directories(test_conversions SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_conversions ${PROJECT_NAME}_conversions)

  catkin_add_gtest(test_clock_mapper test/test_main.cpp test/test_clock_mapper.cpp)
  target_link_libraries(test_clock_mapper ${PROJECT_NAME}_core)

  catkin_add_gtest(test_rejection_watch test/test_main.cpp test/test_rejection_watch.cpp)

  catkin_add_gtest(test_copley_scheduler test/test_main.cpp test/test_copley_scheduler.cpp)
  target_link_libraries(test_copley_scheduler ${PROJECT_NAME}_core)

  catkin_add_gtest(test_transport test/test_main.cpp test/test_transport.cpp)
  target_link_libraries(test_transport ${PROJECT_NAME}_core util pthread)

  # Nodelets against emulated devices over loopback TCP/UDP and a pty.
  find_package(rostest REQUIRED)
  add_rostest_gtest(test_driver_nodelets test/rostest/driver_nodelets.test
    test/rostest/test_driver_nodelets.cpp)
  target_compile_definitions(test_driver_nodelets PRIVATE
    TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test/data")
  target_include_directories(test_driver_nodelets SYSTEM PRIVATE ${catkin_INCLUDE_DIRS}
    ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(test_driver_nodelets ${PROJECT_NAME}_core ${catkin_LIBRARIES}
    ${OpenCV_LIBRARIES} util)
  add_dependencies(test_driver_nodelets ${PROJECT_NAME}_nodelets ${catkin_EXPORTED_TARGETS})
endif()
