image: map.pgm
image: other.pgm
resolution: .inf
