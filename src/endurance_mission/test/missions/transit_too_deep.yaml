name: transit_too_deep
transit: {depth: 14.0, speed: 0.4}
points:
  - {x: 40.0, y: 0.0}
