#pragma once
// Tiny OBJ+MTL scenes written by the tests (z-up, load with UpAxis::kZ).

#include <Eigen/Core>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace minav::test {

struct ObjQuad {
  std::string object;              // OBJ object name
  std::string material;            // MTL material name
  Eigen::Vector3d origin, eu, ev;  // corners origin, +eu, +eu+ev, +ev
};

struct ObjMaterial {
  std::string name;
  Eigen::Vector3d kd{1, 1, 1};
  std::string map_kd;  // texture file name (relative), optional
};

/// Writes dir/name.obj and dir/name.mtl; returns the OBJ path.
inline std::string write_obj(const std::filesystem::path& dir, const std::string& name,
                             const std::vector<ObjQuad>& quads,
                             const std::vector<ObjMaterial>& materials) {
  std::filesystem::create_directories(dir);
  {
    std::ofstream mtl(dir / (name + ".mtl"));
    for (const ObjMaterial& m : materials) {
      mtl << "newmtl " << m.name << "\nKd " << m.kd.x() << " " << m.kd.y() << " " << m.kd.z()
          << "\n";
      if (!m.map_kd.empty())
        mtl << "map_Kd " << m.map_kd << "\n";
    }
  }
  std::ofstream obj(dir / (name + ".obj"));
  obj.precision(17);
  obj << "mtllib " << name << ".mtl\n";
  int base = 1;
  for (const ObjQuad& q : quads) {
    obj << "o " << q.object << "\nusemtl " << q.material << "\n";
    const Eigen::Vector3d c[4] = {q.origin, q.origin + q.eu, q.origin + q.eu + q.ev,
                                  q.origin + q.ev};
    for (const auto& p : c)
      obj << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
    obj << "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n";
    const Eigen::Vector3d n = q.eu.cross(q.ev).normalized();
    obj << "vn " << n.x() << " " << n.y() << " " << n.z() << "\n";
    const int nb = base / 4 + 1;  // one normal per quad
    obj << "f " << base << "/" << base << "/" << nb << " " << base + 1 << "/" << base + 1 << "/"
        << nb << " " << base + 2 << "/" << base + 2 << "/" << nb << "\n";
    obj << "f " << base << "/" << base << "/" << nb << " " << base + 2 << "/" << base + 2 << "/"
        << nb << " " << base + 3 << "/" << base + 3 << "/" << nb << "\n";
    base += 4;
  }
  return (dir / (name + ".obj")).string();
}

inline std::filesystem::path test_dir(const std::string& name) {
  return std::filesystem::path(MINAV_BINARY_DIR) / "test_data" / name;
}

}  // namespace minav::test
