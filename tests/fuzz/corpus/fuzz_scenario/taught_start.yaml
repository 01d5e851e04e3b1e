#set repeat.start=taught
#set camera.exposure=fixed
name: short
world: w.glb
teach: {waypoints: [[0, 0], [1, 0]]}
