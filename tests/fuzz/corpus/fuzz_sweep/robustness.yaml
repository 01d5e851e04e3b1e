# The shipped scenarios at 320 x 240, the repeat starting off the taught start (a lateral offset
# and a heading error in the taught start's own frame, in place of each scenario's own start)
# and under the taught or a dimmed light.
name: robustness
description: The shipped scenarios at 320 x 240 x start offsets x lighting.
scenarios: [../scenarios/*.yaml]
set: {camera.width: 320, camera.height: 240, repeat.start: taught}
grid:
  repeat.start_offset.lateral_m: [-0.05, 0.0, 0.05]
  repeat.start_offset.yaw_deg: [-2.0, 2.0]
  repeat.lighting: [0.6, 1.0]
pass: {min_success_rate: 0.9}
