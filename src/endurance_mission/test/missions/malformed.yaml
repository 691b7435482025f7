name: malformed
transit: {depth: 5.0, speed: 0.4
points:
  - {x: 40.0, y: 0.0}
