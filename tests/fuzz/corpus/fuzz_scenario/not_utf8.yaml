name: short
description: Fig. 5¶.
world: w.glb
teach: {waypoints: [[0, 0], [1, 0]]}
