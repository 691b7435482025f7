name: broken
ice: {freeboard: 0.3, mean_draft: [3.2
melt_hole: {centre: [0, 0]
