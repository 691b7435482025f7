# Calibration of the upward docking camera (camera_calibration_parsers YAML, read by the
# endurance_driver camera nodelet through camera_info_manager). 640x480, about 65 deg horizontal
# field of view; the simulator's upward camera (endurance_sim camera::CameraSpec) renders with these
# intrinsics, so the same file serves the vehicle until the lens is calibrated in the water.
image_width: 640
image_height: 480
camera_name: camera_up
camera_matrix:
  rows: 3
  cols: 3
  data: [500.0, 0.0, 319.5, 0.0, 500.0, 239.5, 0.0, 0.0, 1.0]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [0.0, 0.0, 0.0, 0.0, 0.0]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
projection_matrix:
  rows: 3
  cols: 4
  data: [500.0, 0.0, 319.5, 0.0, 0.0, 500.0, 239.5, 0.0, 0.0, 0.0, 1.0, 0.0]
