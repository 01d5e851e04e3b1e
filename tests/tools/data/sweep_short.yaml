# The sweep tests' sweep: a 2 m stretch of the room at 160 x 120, under two lights.
name: short
scenarios: [../../../scenarios/room.yaml]
set:
  camera.width: 160
  camera.height: 120
  teach.waypoints: [[1.0, 1.5], [3.0, 1.5]]
grid:
  repeat.lighting: [0.6, 1.0]
