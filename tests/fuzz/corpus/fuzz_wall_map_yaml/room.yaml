type: walls
unit: m
polygons:
  - [[0.0, 0.0], [4.0, 0.0], [4.0, 3.2], [0.0, 3.2]]
segments:
  - [[1.0, 1.0], [1.5, 1.0]]
