name: outside_lake
transit: {depth: 5.0, speed: 0.4}
points:
  - {x: 40.0, y: 0.0}
  - {x: 200.0, y: 900.0}
