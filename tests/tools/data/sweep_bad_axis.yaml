name: bad_axis
scenarios: [../../../scenarios/room.yaml]
grid:
  repeat.lighting: [0.6, 1.0]
  repeat.walkers.0.speed_mps: [0.5, 1.0]
