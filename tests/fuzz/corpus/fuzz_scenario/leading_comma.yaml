, 1.2], windows on the left wall).
name: short
world: w.glb
teach: {waypoints: [[0, 0], [1, 0]]}
