# The default simulated profiling mission (`make run`): eight casts over West Lake Bonney's deep
# basin east of the melt hole, on a 150 m grid ordered nearest-neighbour from the hole, at 5 m in
# transit (under the ice's keels, above the halocline). The seed's grid was about 100 m.
name: grid_150m
transit: {depth: 5.0, speed: 0.4}
cast: {target_height: 1.0, bottom_images: true, bin_size: 0.1}
grid: {spacing: 150.0, radius: 400.0, max_points: 8}
