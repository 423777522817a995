{type: walls, polygons: [[[0, 0], [1e-3, 0], [0, 2.5e2]]], segments: []}
