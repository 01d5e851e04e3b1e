name: missing_world
world: nowhere.glb
teach:
  waypoints: [[0, 0], [1, 0]]
