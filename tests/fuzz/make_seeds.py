#!/usr/bin/python3
"""Writes the generated seeds of the fuzz corpora: tiny PNG and JPEG images of every layout the
decoders handle (and headers that claim huge images), and tiny OBJ, glTF and GLB meshes. Run from
anywhere; it writes into tests/fuzz/corpus/{fuzz_png,fuzz_jpeg,fuzz_world}/. The text seeds (the
YAML files, huge.obj) are kept by hand."""
import base64
import io
import json
import pathlib
import struct
import zlib

from PIL import Image

CORPUS = pathlib.Path(__file__).resolve().parent / "corpus"


def gradient(mode, size=(8, 6)):
    w, h = size
    image = Image.new("RGB", size)
    image.putdata([((x * 32) % 256, (y * 40) % 256, ((x + y) * 20) % 256)
                   for y in range(h) for x in range(w)])
    return image.convert(mode)


def write(folder, name, data):
    path = CORPUS / folder / name
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(data)


def png_seeds():
    def save(name, image, **options):
        out = io.BytesIO()
        image.save(out, "PNG", **options)
        write("fuzz_png", name, out.getvalue())

    save("gray8.png", gradient("L"))
    save("gray1.png", gradient("1"))
    save("gray_alpha.png", gradient("LA"))
    save("rgb.png", gradient("RGB"))
    save("rgba.png", gradient("RGBA"))
    save("palette.png", gradient("P"))
    save("palette_trns.png", gradient("P"), transparency=0)
    save("gray16.png", gradient("I").point(lambda v: v * 200).convert("I;16"))
    # 2 and 4 bits per pixel: palettes of 4 and 16 colours.
    save("palette2.png", gradient("RGB").quantize(4), bits=2)
    save("palette4.png", gradient("RGB").quantize(16), bits=4)
    # Layouts Pillow does not write: Adam7 interlacing, 16-bit colour, a tRNS colour key.
    write("fuzz_png", "gray_interlaced.png", raw_png(gradient("L"), 0, 8, interlaced=True))
    write("fuzz_png", "rgb16.png", raw_png(gradient("RGB"), 2, 16))
    write("fuzz_png", "rgb_trns.png",
          raw_png(gradient("RGB"), 2, 8, trns=struct.pack(">3H", 0, 0, 0)))
    write("fuzz_png", "huge_header.png", huge_png())


def huge_png():
    """A header of 1000000 x 1000000 8-bit gray (a terabyte) with two bytes of pixel data."""
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(
            ">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    header = struct.pack(">IIBBBBB", 1000000, 1000000, 8, 0, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(b"\0\0"))
            + chunk(b"IEND", b""))


def raw_png(image, color_type, bit_depth, interlaced=False, trns=None):
    """A PNG of 8-bit gray or RGB pixels, written by hand (filter 0 on every row)."""
    w, h = image.size
    pixels = list(image.getdata())
    channels = 3 if color_type == 2 else 1

    def sample_bytes(pixel):
        values = pixel if channels == 3 else (pixel,)
        if bit_depth == 16:
            return b"".join(struct.pack(">H", v * 257) for v in values)
        return bytes(values)

    def rows(xs, ys):
        return b"".join(b"\0" + b"".join(sample_bytes(pixels[y * w + x]) for x in xs) for y in ys)

    if interlaced:
        # Adam7: (x start, y start, x step, y step) of the seven passes.
        passes = [(0, 0, 8, 8), (4, 0, 8, 8), (0, 4, 4, 8), (2, 0, 4, 4), (0, 2, 2, 4),
                  (1, 0, 2, 2), (0, 1, 1, 2)]
        raw = b""
        for x0, y0, dx, dy in passes:
            xs, ys = range(x0, w, dx), range(y0, h, dy)
            if len(xs) and len(ys):
                raw += rows(xs, ys)
    else:
        raw = rows(range(w), range(h))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(
            ">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    header = struct.pack(">IIBBBBB", w, h, bit_depth, color_type, 0, 0, 1 if interlaced else 0)
    out = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header)
    if trns is not None:
        out += chunk(b"tRNS", trns)
    return out + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")


def jpeg_seeds():
    def save(name, image, **options):
        out = io.BytesIO()
        image.save(out, "JPEG", quality=80, **options)
        write("fuzz_jpeg", name, out.getvalue())

    save("gray.jpg", gradient("L", (16, 16)))
    save("color_420.jpg", gradient("RGB", (16, 16)), subsampling=2)
    save("color_444.jpg", gradient("RGB", (16, 16)), subsampling=0)
    save("progressive.jpg", gradient("RGB", (16, 16)), progressive=True)
    save("cmyk.jpg", gradient("CMYK", (8, 8)))
    save("odd_size.jpg", gradient("RGB", (13, 7)), subsampling=1)
    # Frame headers that claim 65500 x 65500 pixels, the data cut before its end.
    for name, progressive in (("huge_header.jpg", False), ("huge_header_progressive.jpg", True)):
        out = io.BytesIO()
        Image.new("RGB", (16, 16), (100, 150, 200)).save(out, "JPEG", progressive=progressive)
        data = bytearray(out.getvalue())
        at = data.index(b"\xff\xc2" if progressive else b"\xff\xc0")
        data[at + 5:at + 9] = struct.pack(">HH", 65500, 65500)
        write("fuzz_jpeg", name, bytes(data[:-2]))


# A square of two triangles in the xy plane of the file (the floor of a y-up file is xz: this
# square is a wall), and the same as glTF.
POSITIONS = [(0.0, 0.0, 0.0), (2.0, 0.0, 0.0), (2.0, 1.0, 0.0), (0.0, 1.0, 0.0)]
UVS = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]
INDICES = [0, 1, 2, 0, 2, 3]


def obj_seeds():
    lines = ["mtllib fuzz.mtl", "o wall"]
    lines += ["v %g %g %g" % p for p in POSITIONS]
    lines += ["vt %g %g" % t for t in UVS]
    lines += ["vn 0 0 1", "usemtl textured", "f 1/1/1 2/2/1 3/3/1", "usemtl plain",
              "f 1/1/1 3/3/1 4/4/1", "o floor", "v 0 0 0", "v 3 0 0", "v 3 0 -3",
              "f 5 6 7", "l 1 2", "p 3"]
    write("fuzz_world", "textured.obj", ("\n".join(lines) + "\n").encode())
    write("fuzz_world", "plain.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3 4\n")


def gltf_document(buffer_uri, texture_uri):
    binary = b"".join(struct.pack("<3f", *p) for p in POSITIONS)
    binary += b"".join(struct.pack("<2f", *t) for t in UVS)
    binary += b"".join(struct.pack("<H", i) for i in INDICES)
    document = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0, 1]}],
        "nodes": [
            {"mesh": 0, "name": "wall", "scale": [1, 1, -1]},
            {"name": "lamp", "translation": [1, 2, 1],
             "extensions": {"KHR_lights_punctual": {"light": 0}}},
        ],
        "extensionsUsed": ["KHR_lights_punctual"],
        "extensions": {"KHR_lights_punctual": {"lights": [
            {"type": "spot", "intensity": 2.0,
             "spot": {"innerConeAngle": 0.3, "outerConeAngle": 0.7}}]}},
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1},
                                    "indices": 2, "material": 0}]}],
        "materials": [{"doubleSided": False, "emissiveFactor": [0.1, 0.1, 0.1],
                       "pbrMetallicRoughness": {"baseColorTexture": {"index": 0},
                                                "baseColorFactor": [1, 0.9, 0.8, 1]}}],
        "textures": [{"source": 0}],
        "images": [{"uri": texture_uri} if texture_uri else {"bufferView": 3,
                                                              "mimeType": "image/png"}],
        "buffers": [{"byteLength": len(binary)}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 48},
            {"buffer": 0, "byteOffset": 48, "byteLength": 32},
            {"buffer": 0, "byteOffset": 80, "byteLength": 12},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
             "min": [0, 0, 0], "max": [2, 1, 0]},
            {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC2"},
            {"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"},
        ],
    }
    if buffer_uri is not None:
        document["buffers"][0]["uri"] = buffer_uri(binary)
    return document, binary


def gltf_seeds():
    texture = io.BytesIO()
    gradient("RGB", (4, 4)).save(texture, "PNG")
    texture = texture.getvalue()
    document, _ = gltf_document(
        lambda b: "data:application/octet-stream;base64," + base64.b64encode(b).decode(),
        "data:image/png;base64," + base64.b64encode(texture).decode())
    write("fuzz_world", "embedded.gltf", json.dumps(document, indent=1).encode())
    document, _ = gltf_document(
        lambda b: "data:application/octet-stream;base64," + base64.b64encode(b).decode(),
        "fuzz.png")
    write("fuzz_world", "texture_file.gltf", json.dumps(document).encode())

    # GLB: the buffer is the binary chunk, the texture a buffer view of it.
    document, binary = gltf_document(None, None)
    binary += b"\0" * (-len(binary) % 4)
    document["bufferViews"].append(
        {"buffer": 0, "byteOffset": len(binary), "byteLength": len(texture)})
    binary += texture + b"\0" * (-len(texture) % 4)
    document["buffers"][0]["byteLength"] = len(binary)
    text = json.dumps(document, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    glb = struct.pack("<4sII", b"glTF", 2, 12 + 8 + len(text) + 8 + len(binary))
    glb += struct.pack("<I4s", len(text), b"JSON") + text
    glb += struct.pack("<I4s", len(binary), b"BIN\0") + binary
    write("fuzz_world", "textured.glb", glb)


if __name__ == "__main__":
    png_seeds()
    jpeg_seeds()
    obj_seeds()
    gltf_seeds()
