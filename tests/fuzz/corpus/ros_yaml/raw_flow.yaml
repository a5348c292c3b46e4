{image: raw.pgm, resolution: 1, origin: [0, 0, 0], negate: 1, occupied_thresh: 1, free_thresh: 0, mode: raw}
