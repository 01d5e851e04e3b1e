"""Minimal glTF 2.0 binary (.glb) writer: meshes grouped by material, embedded JPEG/PNG
textures, KHR_lights_punctual lights. Geometry is given in the minav world frame (x forward,
y left, z up) and written y-up as glTF requires: (x, y, z)_world -> (x, z, -y)_glTF."""

import io
import json
import struct

import numpy as np
from PIL import Image


def _to_gltf(v):
    v = np.asarray(v, dtype=np.float32).reshape(-1, 3)
    return np.stack([v[:, 0], v[:, 2], -v[:, 1]], axis=1)


class Geometry:
    """Triangles of one material: positions, normals, uvs (world frame), indices."""

    def __init__(self):
        self.positions, self.normals, self.uvs, self.indices = [], [], [], []
        self.count = 0

    def add(self, positions, normals, uvs, indices):
        self.positions.append(np.asarray(positions, np.float32))
        self.normals.append(np.asarray(normals, np.float32))
        self.uvs.append(np.asarray(uvs, np.float32))
        self.indices.append(np.asarray(indices, np.uint32) + self.count)
        self.count += len(positions)


class GlbBuilder:
    def __init__(self):
        self.materials = []  # dicts
        self.material_index = {}
        self.images = []  # (bytes, mime)
        self.geometry = {}  # node name -> (material index, Geometry)
        self.lights = []  # (name, dict, position_world, direction_world)

    def add_image(self, array, fmt="JPEG", quality=88):
        img = Image.fromarray(np.asarray(array, np.uint8))
        buf = io.BytesIO()
        if fmt == "JPEG":
            img.convert("RGB").save(buf, format="JPEG", quality=quality, optimize=True)
            mime = "image/jpeg"
        else:
            img.save(buf, format="PNG", optimize=True)
            mime = "image/png"
        self.images.append((buf.getvalue(), mime))
        return len(self.images) - 1

    def material(self, name, texture=None, color=(1, 1, 1), emissive_texture=None,
                 emissive=(0, 0, 0), double_sided=False):
        """Registers a material (textures: numpy HxWx3 uint8). Returns its name. Single-sided
        materials are drawn from their front only (glTF's default); double_sided for surfaces
        seen from both sides."""
        if name in self.material_index:
            return name
        m = {"name": name,
             "pbrMetallicRoughness": {"baseColorFactor": [float(c) for c in color] + [1.0],
                                      "metallicFactor": 0.0, "roughnessFactor": 1.0}}
        if texture is not None:
            m["pbrMetallicRoughness"]["baseColorTexture"] = {"index": self.add_image(texture)}
        if emissive_texture is not None:
            m["emissiveTexture"] = {"index": self.add_image(emissive_texture)}
        if max(emissive) > 0:
            m["emissiveFactor"] = [float(c) for c in emissive]
        if double_sided:
            m["doubleSided"] = True
        self.material_index[name] = len(self.materials)
        self.materials.append(m)
        return name

    def geom(self, material, node=None):
        """The Geometry bucket of a node (default: one node per material)."""
        node = node or material
        if node not in self.geometry:
            self.geometry[node] = (self.material_index[material], Geometry())
        return self.geometry[node][1]

    def light(self, name, position, intensity, kind="point", direction=(0, 0, -1),
              inner_deg=25.0, outer_deg=40.0, color=(1, 1, 1)):
        d = {"name": name, "type": kind, "color": [float(c) for c in color],
             "intensity": float(intensity)}
        if kind == "spot":
            d["spot"] = {"innerConeAngle": float(np.radians(inner_deg)),
                         "outerConeAngle": float(np.radians(outer_deg))}
        self.lights.append((name, d, np.asarray(position, float), np.asarray(direction, float)))

    def write(self, path):
        bin_chunks = []
        offset = 0
        buffer_views, accessors = [], []

        def add_view(data, target=None):
            nonlocal offset
            raw = data.tobytes() if isinstance(data, np.ndarray) else data
            pad = (-len(raw)) % 4
            bin_chunks.append(raw + b"\0" * pad)
            view = {"buffer": 0, "byteOffset": offset, "byteLength": len(raw)}
            if target:
                view["target"] = target
            buffer_views.append(view)
            offset += len(raw) + pad
            return len(buffer_views) - 1

        def add_accessor(array, kind, component, target, minmax=False):
            view = add_view(np.ascontiguousarray(array), target)
            acc = {"bufferView": view, "componentType": component, "count": int(len(array)),
                   "type": kind}
            if minmax:
                acc["min"] = [float(x) for x in array.min(axis=0)]
                acc["max"] = [float(x) for x in array.max(axis=0)]
            accessors.append(acc)
            return len(accessors) - 1

        meshes, nodes = [], []
        for name, (mat, g) in self.geometry.items():
            if g.count == 0:
                continue
            pos = _to_gltf(np.concatenate(g.positions))
            nrm = _to_gltf(np.concatenate(g.normals))
            uv = np.concatenate(g.uvs).astype(np.float32)
            idx = np.concatenate(g.indices).astype(np.uint32)
            prim = {"attributes": {
                "POSITION": add_accessor(pos, "VEC3", 5126, 34962, minmax=True),
                "NORMAL": add_accessor(nrm, "VEC3", 5126, 34962),
                "TEXCOORD_0": add_accessor(uv, "VEC2", 5126, 34962)},
                "indices": add_accessor(idx, "SCALAR", 5125, 34963), "material": mat}
            meshes.append({"name": name, "primitives": [prim]})
            nodes.append({"name": name, "mesh": len(meshes) - 1})

        images = []
        for data, mime in self.images:
            images.append({"bufferView": add_view(data), "mimeType": mime})

        gltf = {"asset": {"version": "2.0", "generator": "minav tools/worldgen"},
                "scene": 0, "scenes": [{"name": "world", "nodes": []}],
                "nodes": nodes, "meshes": meshes, "materials": self.materials,
                "accessors": accessors, "bufferViews": buffer_views,
                "buffers": [{"byteLength": offset}]}
        if images:
            gltf["images"] = images
            gltf["samplers"] = [{"magFilter": 9729, "minFilter": 9987, "wrapS": 10497,
                                 "wrapT": 10497}]
            gltf["textures"] = [{"sampler": 0, "source": i} for i in range(len(images))]
        if self.lights:
            gltf["extensionsUsed"] = ["KHR_lights_punctual"]
            gltf["extensions"] = {"KHR_lights_punctual": {"lights": [l[1] for l in self.lights]}}
            for i, (name, _, p, d) in enumerate(self.lights):
                node = {"name": name, "translation": [float(x) for x in _to_gltf(p)[0]],
                        "extensions": {"KHR_lights_punctual": {"light": i}}}
                # glTF lights shine along the node's -z; rotate -z onto the wanted direction.
                dg = _to_gltf(d)[0]
                dg = dg / np.linalg.norm(dg)
                a = np.array([0.0, 0.0, -1.0])
                axis = np.cross(a, dg)
                s, c = np.linalg.norm(axis), float(np.dot(a, dg))
                if s > 1e-9:
                    axis = axis / s
                    half = np.arctan2(s, c) / 2
                    q = list(axis * np.sin(half)) + [np.cos(half)]
                    node["rotation"] = [float(x) for x in q]
                elif c < 0:
                    node["rotation"] = [1.0, 0.0, 0.0, 0.0]
                nodes.append(node)
        gltf["scenes"][0]["nodes"] = list(range(len(nodes)))

        js = json.dumps(gltf, separators=(",", ":")).encode()
        js += b" " * ((-len(js)) % 4)
        binary = b"".join(bin_chunks)
        total = 12 + 8 + len(js) + 8 + len(binary)
        with open(path, "wb") as f:
            f.write(struct.pack("<III", 0x46546C67, 2, total))
            f.write(struct.pack("<II", len(js), 0x4E4F534A))
            f.write(js)
            f.write(struct.pack("<II", len(binary), 0x004E4942))
            f.write(binary)
