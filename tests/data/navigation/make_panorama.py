#!/usr/bin/python3
"""Builds panorama.png, the wide gray image the navigation tests cut views from (sideways crops
simulate yaw, zoomed crops forward motion). Sources: scikit-image sample data (Debian package
python3-skimage), see LICENSE.md."""
import os

import numpy as np
from skimage import color, data, transform, io, util

HEIGHT = 400
parts = []
for image in (data.coffee(), data.astronaut(), data.rocket()):
    gray = color.rgb2gray(image[..., :3])
    width = int(round(gray.shape[1] * HEIGHT / gray.shape[0]))
    parts.append(transform.resize(gray, (HEIGHT, width), anti_aliasing=True))
panorama = util.img_as_ubyte(np.clip(np.concatenate(parts, axis=1), 0.0, 1.0))
io.imsave(os.path.join(os.path.dirname(os.path.abspath(__file__)), "panorama.png"), panorama,
          check_contrast=False)
print(panorama.shape)
