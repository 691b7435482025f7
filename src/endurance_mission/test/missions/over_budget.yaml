name: over_budget
transit: {depth: 5.0, speed: 0.4}
grid: {spacing: 50.0, radius: 900.0, max_points: 150}
