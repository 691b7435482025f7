# Four casts close to the melt hole (the system test's mission): a 40 m square walked from the hole.
name: four_points
transit: {depth: 5.0, speed: 0.4}
cast: {target_height: 1.0, bottom_images: true, bin_size: 0.1}
points:
  - {x: 40.0, y: 0.0}
  - {x: 40.0, y: 40.0}
  - {x: 0.0, y: 40.0, cast: {target_height: 1.5}}
  - {x: -40.0, y: 0.0}
