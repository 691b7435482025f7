# Sourced by the Makefile's recipes: the system Python (which has catkin_pkg) must come first.
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH
export ROS_PYTHON_VERSION=3
export ROS_HOME=${ROS_HOME:-$PWD/build/ros_home}
export ROS_LOG_DIR=${ROS_LOG_DIR:-$ROS_HOME/log}
