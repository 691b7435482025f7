# (0, -440): about 11 m of water, far from the shore; a cast to 8 m above the bottom needs
# 3.2 m (ice draft) + 8 m + 2 m (clearance).
name: too_shallow
transit: {depth: 5.0, speed: 0.4}
points:
  - {x: 40.0, y: 0.0}
  - {x: 0.0, y: -440.0, cast: {target_height: 8.0}}
