name: typo
scenarios: [../../../scenarios/room.yaml]
grid:
  repeat.lighting: [0.6, 1.0]
pas: {min_success_rate: 0.9}
