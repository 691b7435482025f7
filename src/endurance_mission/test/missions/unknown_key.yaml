name: unknown_key
transit: {depth: 5.0, speed: 0.4}
points:
  - {x: 40.0, y: 0.0, dpeth: 5.0}
