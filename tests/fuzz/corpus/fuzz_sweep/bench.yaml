# The sweep that tools/bench/bench_sweep.sh times: four runs at 320 x 240, a room and a corridor
# under two lights.
name: bench
scenarios: [../scenarios/room.yaml, ../scenarios/corridor_people.yaml]
set: {camera.width: 320, camera.height: 240}
grid:
  repeat.lighting: [0.6, 1.0]
