image: map.pgm
resolution: -1
origin: [0, 0]
negate: maybe
occupied_thresh: 1.5
free_thresh: 0.7
mode: fancy
