cmake_minimum_required(VERSION 3.10)
project(endurance_msgs)

find_package(catkin REQUIRED COMPONENTS actionlib_msgs geometry_msgs message_generation std_msgs)

add_message_files(
  FILES
  BinnedProfile.msg
  ContactState.msg
  Dvl.msg
  IcePickState.msg
  LightTarget.msg
  MissionState.msg
  NavStatus.msg
  ProfileBin.msg
  RawData.msg
  SondeSample.msg
  SpoolerCommand.msg
  SpoolerState.msg
  ThrusterCommand.msg
  UsblFix.msg
  VelocitySetpoint.msg
)
add_service_files(FILES SetFault.srv SpoolManual.srv)
add_action_files(FILES Dock.action Profile.action)
generate_messages(DEPENDENCIES actionlib_msgs geometry_msgs std_msgs)

catkin_package(CATKIN_DEPENDS actionlib_msgs geometry_msgs message_runtime std_msgs)

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest(test/msgs_roundtrip.test)
endif()
