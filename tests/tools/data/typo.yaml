name: typo
world: nowhere.glb
teach:
  waypoints: [[0, 0], [1, 0]]
repeat:
  sped_mps: 0.1
