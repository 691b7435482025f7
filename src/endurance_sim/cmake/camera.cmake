# Upward camera rendering (ROS-free, OpenCV): library, its gtest and the render_frames tool.
# Included by CMakeLists.txt after catkin_package() and include_directories(include).

find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
include_directories(SYSTEM ${OpenCV_INCLUDE_DIRS})

add_library(${PROJECT_NAME}_camera
  src/camera/scene_config.cpp
  src/camera/upward_camera_renderer.cpp
)
target_link_libraries(${PROJECT_NAME}_camera ${OpenCV_LIBRARIES} ${YAML_CPP_LIBRARIES})

# Writes N frames of a scripted ascent and their labels (`stamp,u,v`) to a directory.
add_executable(render_frames tools/render_frames.cpp)
target_link_libraries(render_frames ${PROJECT_NAME}_camera ${OpenCV_LIBRARIES} Boost::program_options)
# endurance_common (header-only: command_line.h) from the catkin include path.
target_include_directories(render_frames SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})

install(TARGETS ${PROJECT_NAME}_camera
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(TARGETS render_frames RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_${PROJECT_NAME}_camera
    test/camera/test_main.cpp
    test/camera/test_upward_camera_renderer.cpp
  )
  if(TARGET test_${PROJECT_NAME}_camera)
    target_link_libraries(test_${PROJECT_NAME}_camera ${PROJECT_NAME}_camera)
  endif()
endif()

# The live simulated camera on sim time (ROS wrapper over the renderer).
add_executable(upward_camera src/ros/upward_camera_node.cpp)
target_include_directories(upward_camera PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(upward_camera ${PROJECT_NAME}_camera ${PROJECT_NAME}_core
  ${catkin_LIBRARIES} ${YAML_CPP_LIBRARIES})
add_dependencies(upward_camera ${catkin_EXPORTED_TARGETS})
install(TARGETS upward_camera RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
