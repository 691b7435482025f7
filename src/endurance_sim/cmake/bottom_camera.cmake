# The sonde's bottom camera: ROS-free renderer (lake world + OpenCV), its gtest and the live node
# (renders on the profiler's picture triggers). Included by CMakeLists.txt after catkin_package().

# OpenCV is found by CMakeLists.txt.
include_directories(SYSTEM ${OpenCV_INCLUDE_DIRS})

add_library(${PROJECT_NAME}_bottom_camera src/camera/bottom_camera_renderer.cpp)
target_link_libraries(${PROJECT_NAME}_bottom_camera ${PROJECT_NAME}_core ${OpenCV_LIBRARIES})

add_executable(bottom_camera src/ros/bottom_camera_node.cpp)
target_include_directories(bottom_camera PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(bottom_camera ${PROJECT_NAME}_bottom_camera ${catkin_LIBRARIES})
add_dependencies(bottom_camera ${catkin_EXPORTED_TARGETS})

install(TARGETS ${PROJECT_NAME}_bottom_camera
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(TARGETS bottom_camera RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_${PROJECT_NAME}_bottom_camera
    test/camera/test_bottom_camera_renderer.cpp
    test/test_main.cpp
  )
  if(TARGET test_${PROJECT_NAME}_bottom_camera)
    target_compile_definitions(test_${PROJECT_NAME}_bottom_camera PRIVATE
      LAKE_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../config")
    target_link_libraries(test_${PROJECT_NAME}_bottom_camera ${PROJECT_NAME}_bottom_camera)
  endif()
endif()
