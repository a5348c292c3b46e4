image: "/abs/office map.png"
resolution: 0.1
origin:
  - 1.5
  - -2
  - 0.7853981633974483
negate: true
occupied_thresh: 0.9
free_thresh: 0.1
mode: scale
