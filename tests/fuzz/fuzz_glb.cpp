// libFuzzer target: arbitrary bytes as a .glb, read the way tests/export reads the take
// export's file (loadGlb): glbFileProblem on the bytes, tinygltf (Debian's libtinygltf-dev 2.7,
// its implementation compiled here with the fuzzer's coverage hooks and sanitizers, images
// through its stb_image), then glbModelProblem (tests/export/glb_check.h), then every accessor's bytes copied out as the
// test's accessorData does. Contract: tinygltf refuses the file, or glbModelProblem names
// what is wrong, or every index and byte range the test follows is inside the model — any
// crash or sanitizer report (inside tinygltf or stb_image included) is a finding. Seeds:
// takes on the octahedron exported by fc::exportTake (make_export_seeds.cpp).
#define TINYGLTF_IMPLEMENTATION
#define STB_IMAGE_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE_WRITE
#include <tiny_gltf.h>

#include "tests/export/glb_check.h"

#include <cstring>

namespace {

// A .glb the exporter writes is self-contained: no external file is ever read (a damaged
// file's "uri" must not make the fuzzer read the disk).
bool noFile(const std::string&, void*) { return false; }
std::string sameName(const std::string& p, void*) { return p; }
bool readNothing(std::vector<unsigned char>*, std::string* err, const std::string& p, void*) {
  if (err) *err += "external file " + p + " not read\n";
  return false;
}
bool writeNothing(std::string*, const std::string&, const std::vector<unsigned char>&, void*) { return false; }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks({noFile, sameName, readNothing, writeNothing, nullptr});
  tinygltf::Model m;
  std::string err, warn;
  // glbFileProblem first, as loadGlb (the export test's reader) does: tinygltf 2.7 alone hands
  // an image's out-of-range bufferView to stb_image (finding #29).
  if (!fc::testing::glbFileProblem(data, size).empty()) return 0;
  if (!loader.LoadBinaryFromMemory(&m, &err, &warn, data, static_cast<unsigned int>(size), "")) return 0;
  if (!fc::testing::glbModelProblem(m).empty()) return 0;
  // Every accessor's elements, as the export test copies them (memcpy from the buffer).
  std::vector<unsigned char> element;
  for (const auto& a : m.accessors) {
    const auto& v = m.bufferViews[std::size_t(a.bufferView)];
    const std::size_t bytes = fc::testing::gltfComponentBytes(a.componentType) * fc::testing::gltfComponents(a.type);
    const std::size_t stride = v.byteStride ? v.byteStride : bytes;
    const unsigned char* base = m.buffers[std::size_t(v.buffer)].data.data() + v.byteOffset + a.byteOffset;
    element.resize(bytes);
    for (std::size_t i = 0; i < a.count; ++i) std::memcpy(element.data(), base + i * stride, bytes);
  }
  return 0;
}
