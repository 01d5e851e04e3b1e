# sweeps/robustness.yaml with the camera's auto-exposure on in teach and repeat.
name: robustness_auto_exposure
description: The shipped scenarios at 320 x 240 x start offsets x lighting, auto-exposure on.
scenarios: [../scenarios/*.yaml]
set: {camera.width: 320, camera.height: 240, repeat.start: taught, camera.exposure: auto}
grid:
  repeat.start_offset.lateral_m: [-0.05, 0.0, 0.05]
  repeat.start_offset.yaw_deg: [-2.0, 2.0]
  repeat.lighting: [0.6, 1.0]
pass: {min_success_rate: 0.9}
