// Parameter trees (endurance_common::ParamValue) from the same YAML files roslaunch loads, so that
// a program without a roscore (the mission harness, offline tools) configures the filter exactly
// as the launch files configure the nodelet, which reads the parameter server with
// endurance_common::privateParams.
#pragma once

#include <endurance_common/params.h>

#include <string>
#include <vector>

namespace endurance_nav {

/// Loads YAML files into one tree as successive `rosparam load` into one namespace do: later
/// files override earlier keys, mappings merge. Scalars become int, double, bool or string as
/// rosparam reads them. Throws std::runtime_error naming the file on a missing or malformed file.
endurance_common::ParamValue paramsFromYamlFiles(const std::vector<std::string>& files);

/// Sets the value at a '/'-separated path, creating the mappings on the way.
void setParam(endurance_common::ParamValue* tree, const std::string& path,
              endurance_common::ParamValue value);

}  // namespace endurance_nav
