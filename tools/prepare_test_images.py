#!/usr/bin/python3
"""Builds the registration test photographs in tests/data/ from scikit-image's sample data
(Debian python3-skimage; public-domain and CC0 photographs, see tests/data/LICENSE.md).

Each photo is centre-cropped to 4:3, resized to 736 x 552 (anti-aliased when shrinking, cubic spline when
enlarging) and saved as 8-bit gray PNG. The tests cut 640 x 480 windows out of these at known
sub-pixel offsets, so a shifted pair never contains invented border content.
Run with /usr/bin/python3 (Debian's interpreter, where skimage lives)."""
import os
import sys

import numpy as np
import skimage
import skimage.color
import skimage.io
import skimage.transform

SOURCES = ["coffee.png", "astronaut.png", "rocket.jpg"]
WIDTH, HEIGHT = 736, 552


def main():
    data = os.path.join(os.path.dirname(skimage.__file__), "data")
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..",
                                                             "tests", "data")
    for name in SOURCES:
        img = skimage.io.imread(os.path.join(data, name))
        if img.ndim == 3:
            img = skimage.color.rgb2gray(img[..., :3]) * 255.0
        img = img.astype(np.float64)
        h, w = img.shape
        if w * 3 > h * 4:
            cw = h * 4 // 3
            img = img[:, (w - cw) // 2:(w - cw) // 2 + cw]
        else:
            ch = w * 3 // 4
            img = img[(h - ch) // 2:(h - ch) // 2 + ch, :]
        img = skimage.transform.resize(img, (HEIGHT, WIDTH), order=3,
                                       anti_aliasing=img.shape[1] > WIDTH, preserve_range=True)
        img = np.clip(np.rint(img), 0, 255).astype(np.uint8)
        dst = os.path.join(out, "photo_" + os.path.splitext(name)[0] + ".png")
        skimage.io.imsave(dst, img, check_contrast=False)
        print(dst, img.shape)


if __name__ == "__main__":
    main()
