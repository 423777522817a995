# free-standing walls only
type: walls
unit: mm
segments:
  - [[0, 0], [1000, 0]]
  - [[0, 500], [1000, 1500]]
