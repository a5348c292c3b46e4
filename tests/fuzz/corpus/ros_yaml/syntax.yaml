image: [unclosed
resolution: 0.05
