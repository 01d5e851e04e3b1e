"""Textures with natural-image structure at several scales: CC0/public-domain photographs from
scikit-image's data folder and seeded multi-scale procedural patterns (no white noise)."""

import os

import numpy as np
import skimage
import skimage.io
from PIL import Image, ImageDraw
from scipy.ndimage import gaussian_filter, map_coordinates

DATA = os.path.join(os.path.dirname(skimage.__file__), "data")

# Every photograph used, with the licence stated by scikit-image (skimage/data/_fetchers.py).
PHOTO_LICENCES = {
    "brick.png": "Bricks25 from CC0Textures (cc0textures.com), CC0 1.0",
    "gravel.png": "Gravel04 from CC0Textures (cc0textures.com), CC0 1.0",
    "grass.png": "Grass from CC0Textures (cc0textures.com), CC0 1.0",
    "astronaut.png": "Eileen Collins, NASA; public domain",
    "coffee.png": "Rachel Michetti, CC0",
    "chelsea.png": "Stefan van der Walt, CC0",
    "camera.png": "Lav Varshney, CC0",
    "rocket.jpg": "SpaceX, public domain",
    "hubble_deep_field.jpg": "NASA, public domain",
    "text.png": "scikit-image sample, no known copyright restrictions (public domain)",
    "page.png": "scikit-image sample, no known copyright restrictions (public domain)",
    "coins.png": "Greek coins, Brooklyn Museum, no known copyright restrictions",
    "moon.png": "scikit-image sample, no known copyright restrictions",
}


def photo(name, size=None):
    img = skimage.io.imread(os.path.join(DATA, name))
    if img.ndim == 2:
        img = np.stack([img] * 3, axis=-1)
    img = img[..., :3].astype(np.uint8)
    if size is not None:
        img = np.asarray(Image.fromarray(img).resize(size, Image.LANCZOS))
    return img


def fractal(rng, h, w, octaves=6, base_sigma=1.0, persistence=0.6):
    """Tileable 1/f-like noise in [0, 1]: Gaussian-smoothed noise at octave scales, coarse
    scales strongest."""
    out = np.zeros((h, w))
    for k in range(octaves):
        n = gaussian_filter(rng.standard_normal((h, w)), base_sigma * 2 ** k, mode="wrap")
        n /= n.std() + 1e-12
        out += persistence ** (octaves - 1 - k) * n
    out -= out.min()
    return out / (out.max() + 1e-12)


def tint(gray01, color, contrast=1.0):
    """color * (1 + contrast * (g - mean g)): a pattern around a mean colour."""
    g = np.asarray(gray01, float)
    g = 1.0 + (g - g.mean()) * contrast
    return shade(g, color)


def shade(g, color):
    """color * g (g around 1 for the mean colour)."""
    g = np.asarray(g, float)
    return np.clip(g[..., None] * np.asarray(color, float)[None, None, :], 0, 255).astype(
        np.uint8)


def floor_tiles(rng, size=512, tiles=4, base=(150, 150, 145), grout=0.55):
    """Vinyl floor tiles: per-tile tone, mottled speckle at several scales, dark grout."""
    f = 0.6 * fractal(rng, size, size, 5, 1.0) + 0.4 * fractal(rng, size, size, 3, 8.0)
    t = size // tiles
    tone = rng.uniform(0.85, 1.15, (tiles, tiles))
    tone_map = np.kron(tone, np.ones((t, t)))
    g = (0.75 + 0.5 * (f - 0.5)) * tone_map
    yy, xx = np.mgrid[0:size, 0:size]
    lines = ((xx % t) < 3) | ((yy % t) < 3)
    g[lines] *= grout
    return shade(g / 0.75, base)


def plaster(rng, size=512, color=(205, 200, 188), contrast=0.35):
    """Painted plaster: low-frequency blotches and fine grain."""
    f = 0.7 * fractal(rng, size, size, 6, 2.0, 0.7) + 0.3 * fractal(rng, size, size, 3, 0.7)
    return tint(f, color, contrast)


def ceiling_tiles(rng, size=256, color=(225, 225, 220)):
    f = fractal(rng, size, size, 4, 0.8)
    g = 0.85 + 0.25 * (f - 0.5)
    yy, xx = np.mgrid[0:size, 0:size]
    g[((xx % size) < 4) | ((yy % size) < 4)] *= 0.6
    return shade(g / 0.85, color)


def wood(rng, size=512, color=(160, 110, 70), rings=18.0, vertical=False):
    """Wood grain: distorted rings along one axis plus fine fibres."""
    yy, xx = np.mgrid[0:size, 0:size] / size
    warp = fractal(rng, size, size, 5, 4.0)
    fibres = fractal(rng, size, size, 2, 0.6)
    phase = (xx if vertical else yy) * rings + 3.0 * warp
    g = 1.0 + 0.22 * np.sin(2 * np.pi * phase) + 0.16 * (fibres - 0.5)
    return shade(g, color)


def books(rng, size=512, rows=4):
    """Book spines on shelf boards: random widths, colours and title bands."""
    img = Image.new("RGB", (size, size), (60, 45, 35))
    d = ImageDraw.Draw(img)
    palette = [(150, 30, 30), (30, 60, 140), (40, 110, 60), (200, 170, 60), (90, 40, 110),
               (210, 210, 200), (30, 30, 30), (170, 90, 40), (70, 130, 150)]
    row_h = size // rows
    for r in range(rows):
        y0, y1 = r * row_h + 10, (r + 1) * row_h - 4
        x = 4
        while x < size - 8:
            w = int(rng.integers(10, 34))
            h = int(rng.integers(int(0.6 * (y1 - y0)), y1 - y0))
            c = palette[int(rng.integers(len(palette)))]
            c = tuple(int(np.clip(v * rng.uniform(0.7, 1.2), 0, 255)) for v in c)
            d.rectangle([x, y1 - h, x + w - 2, y1], fill=c)
            for _ in range(int(rng.integers(1, 4))):
                by = int(rng.integers(y1 - h + 5, y1 - 8))
                d.rectangle([x + 2, by, x + w - 4, by + 3], fill=(235, 225, 190))
            x += w
            if rng.random() < 0.08:
                x += int(rng.integers(20, 60))
        d.rectangle([0, y1, size, y1 + 8], fill=(120, 85, 55))
    a = np.asarray(img).astype(float)
    a *= 0.85 + 0.3 * fractal(rng, size, size, 4, 1.0)[..., None]
    return np.clip(a, 0, 255).astype(np.uint8)


def poster(name, size=(384, 512), border=24):
    """A photograph with a white border (size: width, height in pixels)."""
    w, h = size
    inner = photo(name, (w - 2 * border, h - 2 * border))
    out = np.full((h, w, 3), 245, np.uint8)
    out[border:h - border, border:w - border] = inner
    return out


def whiteboard(rng, size=(768, 384)):
    w, h = size
    img = Image.new("RGB", (w, h), (236, 238, 240))
    d = ImageDraw.Draw(img)
    colours = [(20, 30, 120), (20, 20, 20), (160, 20, 20), (20, 110, 40)]
    for _ in range(14):
        c = colours[int(rng.integers(len(colours)))]
        x, y = rng.uniform(30, w - 30), rng.uniform(30, h - 30)
        pts = [(x, y)]
        heading = rng.uniform(0, 2 * np.pi)
        for _ in range(int(rng.integers(8, 30))):
            heading += rng.normal(0, 0.5)
            x = float(np.clip(x + 12 * np.cos(heading), 10, w - 10))
            y = float(np.clip(y + 12 * np.sin(heading), 10, h - 10))
            pts.append((x, y))
        d.line(pts, fill=c, width=4)
    for _ in range(4):
        x0, y0 = rng.uniform(20, w - 200), rng.uniform(20, h - 120)
        d.rectangle([x0, y0, x0 + rng.uniform(60, 180), y0 + rng.uniform(40, 100)],
                    outline=colours[int(rng.integers(len(colours)))], width=4)
    a = np.asarray(img).copy()
    text = photo("text.png", (300, 115))
    a[h - 140:h - 25, 40:340] = np.minimum(a[h - 140:h - 25, 40:340], text)
    return a


def cork_board(rng, size=(640, 384)):
    w, h = size
    f = 0.5 * fractal(rng, h, w, 3, 0.6) + 0.5 * fractal(rng, h, w, 5, 2.0)
    a = tint(f, (185, 135, 85), 0.9).astype(float)
    img = Image.fromarray(np.clip(a, 0, 255).astype(np.uint8))
    sheets = [photo("page.png"), photo("text.png"), photo("coins.png")]
    for i in range(7):
        sw, sh = int(rng.integers(90, 150)), int(rng.integers(110, 180))
        if i < len(sheets):
            sheet = Image.fromarray(sheets[i]).resize((sw, sh))
        else:
            sheet = Image.new("RGB", (sw, sh), tuple(int(v) for v in rng.integers(170, 250, 3)))
            ds = ImageDraw.Draw(sheet)
            for ly in range(12, sh - 10, 9):
                ds.line([(8, ly), (int(rng.integers(sw // 2, sw - 8)), ly)], fill=(40, 40, 40),
                        width=2)
        x, y = int(rng.integers(5, w - sw - 5)), int(rng.integers(5, h - sh - 5))
        img.paste(sheet, (x, y))
        ImageDraw.Draw(img).ellipse([x + sw // 2 - 4, y + 2, x + sw // 2 + 4, y + 10],
                                    fill=(200, 30, 30))
    return np.asarray(img)


def door(rng, size=(256, 512)):
    w, h = size
    base = wood(rng, 512, (150, 105, 65), rings=10, vertical=True)
    a = np.asarray(Image.fromarray(base).resize((w, h))).astype(float)
    for (x0, y0, x1, y1) in [(30, 40, w - 30, h // 2 - 20), (30, h // 2 + 20, w - 30, h - 40)]:
        a[y0:y1, x0:x0 + 6] *= 0.6
        a[y0:y0 + 6, x0:x1] *= 0.6
        a[y0:y1, x1 - 6:x1] *= 1.2
        a[y1 - 6:y1, x0:x1] *= 1.2
    return np.clip(a, 0, 255).astype(np.uint8)


def outdoor(rng, size=(1024, 512)):
    """A bright outdoor view: sky with clouds, a tree line and a lawn (image rows top-down)."""
    w, h = size
    yy, xx = np.mgrid[0:h, 0:w]
    sky = np.zeros((h, w, 3))
    t = yy / h
    sky[..., 0] = 150 + 70 * t
    sky[..., 1] = 190 + 45 * t
    sky[..., 2] = 245
    clouds = fractal(rng, h, w, 6, 2.0, 0.65)
    c = np.clip((clouds - 0.5) * 3.0, 0, 1)[..., None]
    sky = sky * (1 - c) + 250 * c
    # Tree line: a ridge profile from 1-D multi-scale noise, foliage from the grass photo.
    ridge = fractal(rng, 1, w, 6, 3.0, 0.7)[0]
    horizon = (0.42 + 0.25 * ridge) * h
    grass = photo("grass.png", (w, h)).astype(float) / 255.0
    foliage = np.stack([40 + 90 * grass[..., 0], 80 + 120 * grass[..., 1], 30 + 60 * grass[..., 2]],
                       -1)
    trees = yy > horizon[None, :]
    img = np.where(trees[..., None], foliage, sky)
    lawn_top = int(0.82 * h)
    lawn = photo("grass.png", (w, h - lawn_top)).astype(float)
    img[lawn_top:] = np.stack([0.55 * lawn[..., 0] + 60, 0.8 * lawn[..., 1] + 80,
                               0.4 * lawn[..., 2] + 30], -1)
    # A few distant building blocks for straight edges.
    for _ in range(4):
        x0 = int(rng.integers(0, w - 150))
        bw = int(rng.integers(60, 150))
        top = int(rng.integers(int(0.3 * h), int(0.5 * h)))
        shade = rng.uniform(170, 230)
        img[top:lawn_top, x0:x0 + bw] = [shade, shade * 0.95, shade * 0.9]
        for wy in range(top + 10, lawn_top - 20, 28):
            for wx in range(x0 + 8, x0 + bw - 16, 22):
                img[wy:wy + 14, wx:wx + 10] = [90, 110, 140]
    return np.clip(img, 0, 255).astype(np.uint8)


def brick(size=512):
    """The brick photo turned to horizontal courses, brightened towards a mean of about 140."""
    a = np.rot90(photo("brick.png", (size, size))).astype(float)
    a = 140.0 + (a - a.mean()) * 1.3
    return np.clip(a * np.array([1.05, 0.92, 0.85]), 0, 255).astype(np.uint8)


def painted_low_texture(rng, size=256, color=(200, 198, 190)):
    """The deliberate low-texture paint: only faint, very low-frequency shading."""
    f = fractal(rng, size, size, 3, 16.0, 0.8)
    return tint(f, color, 0.06)


# --- Additions for the generated world family (tools/worldgen/family.py) ---------------------
# Nothing above uses them: the shipped worlds are unchanged.

# Photographs the family uses beyond those above (licences as scikit-image states them).
FAMILY_PHOTO_LICENCES = {
    "retina.jpg": "Fundus photograph, Mikael Häggström (wikimedia), CC0 1.0",
    "cell.png": "scikit-image sample (cell), CC0",
    "ihc.png": "immunohistochemistry sample, scikit-image, no known copyright restrictions",
    "clock_motion.png": "Stefan van der Walt, released into the public domain",
    "gravel.png": "Gravel04 from CC0Textures (cc0textures.com), CC0 1.0",
}


def paint(rng, size=256, color=(205, 200, 188), contrast=0.3, sigma=1.5):
    """Painted wall, faster than plaster(): blotches at a few scales and a fine grain. A
    contrast of 0.05 or less is a nearly blank wall."""
    f = 0.75 * fractal(rng, size, size, 5, sigma, 0.7) + 0.25 * fractal(rng, size, size, 2, 0.6)
    return tint(f, color, contrast)


def poster_crop(name, crop, size=(384, 512), border=20):
    """A crop (x0, y0, x1, y1 as fractions of the photo) of a photograph with a white border."""
    img = photo(name)
    h, w = img.shape[:2]
    x0, y0, x1, y1 = crop
    part = img[int(y0 * h):max(int(y0 * h) + 8, int(y1 * h)),
               int(x0 * w):max(int(x0 * w) + 8, int(x1 * w))]
    W, H = size
    inner = np.asarray(Image.fromarray(part).resize((W - 2 * border, H - 2 * border),
                                                    Image.LANCZOS))
    out = np.full((H, W, 3), 245, np.uint8)
    out[border:H - border, border:W - border] = inner
    return out


def wood_planks(rng, size=512, color=(150, 110, 75), planks=6, vertical=True):
    """Planks of wood grain with dark seams and a tone per plank (panelling, parquet)."""
    g = wood(rng, size, color, rings=12.0, vertical=vertical).astype(float)
    k = size // planks
    tone = np.repeat(rng.uniform(0.82, 1.15, planks + 1), k)[:size]
    if vertical:
        g *= tone[None, :, None]
        g[:, (np.arange(size) % k) < 3] *= 0.45
    else:
        g *= tone[:, None, None]
        g[(np.arange(size) % k) < 3, :] *= 0.45
    return np.clip(g, 0, 255).astype(np.uint8)


def carpet(rng, size=256, color=(110, 100, 95), contrast=0.5):
    """Carpet: fine fibres over soft blotches."""
    f = 0.55 * fractal(rng, size, size, 2, 0.5) + 0.45 * fractal(rng, size, size, 4, 3.0)
    return tint(f, color, contrast)


def fabric(rng, size=256, color=(70, 90, 120)):
    """Woven upholstery: a fine weave and soft shading."""
    yy, xx = np.mgrid[0:size, 0:size]
    weave = 0.08 * np.sin(xx * 1.9) * np.sin(yy * 1.9)
    f = fractal(rng, size, size, 4, 2.0)
    return shade(1.0 + weave + 0.3 * (f - 0.5), color)


def radiator(rng, size=(256, 128)):
    """A panel radiator seen from the front: vertical fins, light paint."""
    w, h = size
    xx = np.arange(w)
    fins = 0.85 + 0.15 * np.cos(2 * np.pi * xx / 9.0)
    g = np.tile(fins, (h, 1))
    g[:6] *= 0.8
    g[-6:] *= 0.75
    g *= 0.95 + 0.1 * fractal(rng, h, w, 3, 2.0)
    return shade(g, (225, 225, 220))


def cabinet_front(rng, size=(256, 256), rows=3, color=(150, 155, 160)):
    """A cabinet front: drawer or door panels with dark gaps and handles."""
    w, h = size
    g = 0.95 + 0.1 * fractal(rng, h, w, 3, 3.0)
    rh = h // rows
    for r in range(rows + 1):
        g[max(0, r * rh - 2):r * rh + 2] *= 0.35
    g[:, :3] *= 0.4
    g[:, -3:] *= 0.4
    for r in range(rows):
        cy = r * rh + rh // 3
        g[cy - 3:cy + 3, w // 2 - 22:w // 2 + 22] *= 0.3
    return shade(g, color)


def sign(rng, size=(384, 128), color=(30, 90, 60)):
    """A room sign: a coloured band and a line of text (the skimage text sample)."""
    w, h = size
    a = np.zeros((h, w, 3), np.uint8)
    a[:] = color
    t = photo("text.png", (w - 40, h - 50))
    band = np.stack([t[..., 0]] * 3, -1)
    a[25:h - 25, 20:w - 20] = np.where(band > 128, 240, 20).astype(np.uint8)
    return a
