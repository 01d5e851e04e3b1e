// Fuzz target: mesh files through the world loader (engine/world, assimp). load_world reads a
// path, so the input is written to a scratch folder of this process, named by its content:
// world.glb for binary glTF (it starts with "glTF"), world.gltf for JSON glTF (it starts with
// '{'), world.obj otherwise. The folder also holds a material library (fuzz.mtl) whose material
// has a texture (fuzz.png), for OBJ inputs that use them ("mtllib fuzz.mtl", "usemtl textured").
#include <cstdint>
#include <cstdlib>
#include <opencv2/core.hpp>
#include <string>

#include "core/image_file.hpp"
#include "engine/world/world.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

const minav::fuzz::ScratchFolder& folder() {
  static const minav::fuzz::ScratchFolder scratch("world");
  static const bool written = [] {
    scratch.write("fuzz.mtl",
                  "newmtl textured\nKd 0.8 0.7 0.6\nmap_Kd fuzz.png\n"
                  "newmtl plain\nKd 0.5 0.5 0.5\nKe 0.1 0.1 0.1\n");
    const cv::Mat texture(4, 4, CV_8UC3, cv::Scalar(40, 120, 200));
    return minav::io::write_image(scratch.path() / "fuzz.png", texture);
  }();
  if (!written)
    std::abort();
  return scratch;
}

std::string file_name(std::string_view bytes) {
  if (bytes.starts_with("glTF"))
    return "world.glb";
  const auto first = bytes.find_first_not_of(" \t\r\n");
  if (first != std::string_view::npos && bytes[first] == '{')
    return "world.gltf";
  return "world.obj";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const minav::fuzz::ScratchFolder& scratch = folder();
  const std::string_view bytes = minav::fuzz::as_text(data, size);
  const std::filesystem::path file = scratch.write(file_name(bytes), bytes);
  minav::fuzz::load_or_refuse([&] { (void)minav::world::load_world(file.string()); });
  std::filesystem::remove(file);
  return 0;
}
