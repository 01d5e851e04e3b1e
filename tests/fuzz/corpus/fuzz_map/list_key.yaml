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
? - {file: key_0000.png, source_frame: 1}
