"""Wavefront OBJ writer with the interface of glb.GlbBuilder: the same materials, geometry
buckets and textures, written as NAME.obj + NAME.mtl + one image file per texture.

OBJ has no up-axis convention and no unit: the file is written Y up ((x, y, z)_world ->
(x, z, -y)_file, like glTF) or Z up (the world frame as is), in metres or in millimetres. A
scenario declares how to read it: `world: {file: NAME/NAME.obj, up_axis: z, scale: 0.001}`.
OBJ carries no lights (KHR_lights_punctual has no OBJ counterpart): light() records them so the
caller can put them in the scenario, write() ignores them. Texture V runs up in OBJ (OpenGL's
convention) and down in glTF, so v_obj = 1 - v_glTF."""

import os

import numpy as np

from glb import GlbBuilder


class ObjBuilder(GlbBuilder):
    def __init__(self, up_axis="y", units_per_m=1.0):
        super().__init__()
        if up_axis not in ("y", "z"):
            raise ValueError(f"up_axis must be y or z, got {up_axis!r}")
        self.up_axis = up_axis
        self.units_per_m = float(units_per_m)

    def _to_file(self, v, scale):
        v = np.asarray(v, np.float64).reshape(-1, 3)
        if self.up_axis == "y":
            v = np.stack([v[:, 0], v[:, 2], -v[:, 1]], 1)
        return v * scale

    def write(self, path):
        folder = os.path.dirname(path)
        base = os.path.splitext(os.path.basename(path))[0]
        ext = {"image/jpeg": "jpg", "image/png": "png"}
        image_files = []
        for i, (data, mime) in enumerate(self.images):
            name = f"{base}_tex{i:02d}.{ext[mime]}"
            with open(os.path.join(folder, name), "wb") as f:
                f.write(data)
            image_files.append(name)

        mtl = [f"# {base}.mtl, written by minav tools/worldgen (objwriter.py)", ""]
        for m in self.materials:
            pbr = m["pbrMetallicRoughness"]
            c = pbr["baseColorFactor"][:3]
            e = m.get("emissiveFactor", [0.0, 0.0, 0.0])
            mtl += [f"newmtl {m['name']}",
                    "Ka 0 0 0",
                    f"Kd {c[0]:.4f} {c[1]:.4f} {c[2]:.4f}",
                    "Ks 0 0 0",
                    f"Ke {e[0]:.4f} {e[1]:.4f} {e[2]:.4f}",
                    "Ns 1", "d 1", "illum 1"]
            if "baseColorTexture" in pbr:
                mtl.append(f"map_Kd {image_files[pbr['baseColorTexture']['index']]}")
            if "emissiveTexture" in m:
                mtl.append(f"map_Ke {image_files[m['emissiveTexture']['index']]}")
            mtl.append("")
        with open(os.path.join(folder, base + ".mtl"), "w") as f:
            f.write("\n".join(mtl))

        digits = 1 if self.units_per_m >= 100 else 4
        unit = {1.0: "metres", 1000.0: "millimetres"}.get(self.units_per_m,
                                                          f"{self.units_per_m:g} units per metre")
        out = [f"# {base}.obj, written by minav tools/worldgen (objwriter.py)",
               f"# up axis {self.up_axis}, {unit}", f"mtllib {base}.mtl"]
        offset = 0
        for name, (mat, g) in self.geometry.items():
            if g.count == 0:
                continue
            pos = self._to_file(np.concatenate(g.positions), self.units_per_m)
            nrm = self._to_file(np.concatenate(g.normals), 1.0)
            uv = np.concatenate(g.uvs).astype(np.float64)
            idx = np.concatenate(g.indices).reshape(-1, 3) + offset + 1
            out.append(f"o {name}")
            out.append(f"usemtl {self.materials[mat]['name']}")
            fmt = f"v %.{digits}f %.{digits}f %.{digits}f"
            out += [fmt % tuple(p) for p in pos]
            out += ["vt %.4f %.4f" % (t[0], 1.0 - t[1]) for t in uv]
            out += ["vn %.4f %.4f %.4f" % tuple(n) for n in nrm]
            out += [f"f {a}/{a}/{a} {b}/{b}/{b} {c}/{c}/{c}" for a, b, c in idx]
            offset += len(pos)
        with open(path, "w") as f:
            f.write("\n".join(out) + "\n")
        return [path, os.path.join(folder, base + ".mtl")] + [
            os.path.join(folder, n) for n in image_files]
