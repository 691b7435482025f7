# Static frames of the lake in `map` (ENU, origin at the melt-hole centre at the water line, z up).
# Published by endurance_mission/frame_publisher; the navigation filter reads the transponder's
# position from tf, so this file is the one place it is set.
frames:
  - {parent: map, child: melt_hole, xyz: [0.0, 0.0, 0.0], rpy: [0.0, 0.0, 0.0]}
  # USBL transponder hung through a small hole near the melt hole at 8 m depth (seed: 8 m). Must
  # equal `usbl_transponder.position` of the lake world (config/lake/west_lake_bonney.yaml), where
  # the simulator places it.
  - {parent: map, child: usbl_transponder, xyz: [6.0, 4.0, -8.0], rpy: [0.0, 0.0, 0.0]}
