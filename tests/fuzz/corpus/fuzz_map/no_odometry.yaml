format: minav-map
version: 1
parameters: {nmi_threshold: 0.5, max_heading_change_deg: 5, bins: 16, levels: 1}
camera: {width: 8, height: 6, fx: 4, fy: 4, cx: 4, cy: 3}
frame_count: 3
key_images:
  - {file: key_0000.png, source_frame: 0}
  - {file: key_0000.png, source_frame: 1}
  - {file: key_0001.png, source_frame: 2}
