# minav key-image map (section II.C): images in path order.
format: minav-map
version: 1
parameters:
  nmi_threshold: 0.45
  max_heading_change_deg: 3
  bins: 8
  levels: 3
camera:
  width: 8
  height: 6
  fx: 6.9282032302755088
  fy: 6.9282032302755088
  cx: 3.5
  cy: 2.5
frame_count: 12
key_images:
  - file: key_0000.png
    source_frame: 0
    pose: {time_s: 0, x_m: 0, y_m: 0, z_m: 0.45, qx: 0, qy: 0, qz: 0, qw: 1}
    odometry: {distance_m: 0, x_m: 0, y_m: 0, yaw_rad: 0}
  - file: key_0001.png
    source_frame: 11
    pose: {time_s: 1.5, x_m: 0.4, y_m: 0.01, z_m: 0.45, qx: 0, qy: 0, qz: 0.0087, qw: 0.99996}
    odometry: {distance_m: 0.4, x_m: 0.4, y_m: 0.01, yaw_rad: 0.0175}
