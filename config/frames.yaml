# Static frames of the lake in `map` (ENU, origin at the melt-hole centre at the water line, z up).
# Published by endurance_mission/frame_publisher; the navigation filter reads the transponder's
# position from tf, so this file is the one place it is set.
frames:
  - {parent: map, child: melt_hole, xyz: [0.0, 0.0, 0.0], rpy: [0.0, 0.0, 0.0]}
  # USBL transponder hung through the melt hole's side hole at 8 m depth (seed: 8 m).
  - {parent: map, child: usbl_transponder, xyz: [3.0, 0.0, -8.0], rpy: [0.0, 0.0, 0.0]}
