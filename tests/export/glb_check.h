#pragma once
// What the export test needs of a glTF model read by tinygltf before it copies accessor data
// out of the buffers (tinygltf parses the indices but does not check that they, and the
// byte ranges they name, fit): every index in range, every accessor's bytes inside its buffer
// view and the view inside its buffer, animation samplers with as many outputs as inputs
// (× the targets for weights). The export test asserts an empty answer on its .glb;
// tests/fuzz/fuzz_glb.cpp feeds tinygltf damaged files and checks the same contract.
// Header-only, tinygltf's types: include <tiny_gltf.h> first.
//
// glbFileProblem runs *before* tinygltf, on the file's bytes (finding #29, fuzz_glb): tinygltf
// 2.7 hands an image's bufferView to stb_image as &buffer[byteOffset], byteLength without
// checking that the view lies inside the buffer, so a damaged .glb made stb_image read past the
// end of the buffer (ASan: heap-buffer-overflow in stbi__get8). It checks the GLB container
// and that every bufferView fits its buffer (the embedded one: the BIN chunk), which is what
// makes the image hand-over safe; loadGlb is the two together, as the export test reads.
#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace fc::testing {

// Bytes per component of a glTF componentType; 0 if unknown.
inline std::size_t gltfComponentBytes(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    case TINYGLTF_COMPONENT_TYPE_DOUBLE: return 8;
    default: return 0;
  }
}

inline std::size_t gltfComponents(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    case TINYGLTF_TYPE_MAT2: return 4;
    case TINYGLTF_TYPE_MAT3: return 9;
    case TINYGLTF_TYPE_MAT4: return 16;
    default: return 0;
  }
}

// "" if the model can be read as the export test reads it, else what is wrong.
inline std::string glbModelProblem(const tinygltf::Model& m) {
  auto in = [](int i, std::size_t n) { return i >= 0 && std::size_t(i) < n; };
  for (std::size_t v = 0; v < m.bufferViews.size(); ++v) {
    const auto& bv = m.bufferViews[v];
    if (!in(bv.buffer, m.buffers.size())) return "bufferView " + std::to_string(v) + " names no buffer";
    const std::size_t size = m.buffers[std::size_t(bv.buffer)].data.size();
    if (bv.byteOffset > size || bv.byteLength > size - bv.byteOffset)
      return "bufferView " + std::to_string(v) + " reaches past the end of its buffer";
  }
  for (std::size_t a = 0; a < m.accessors.size(); ++a) {
    const auto& ac = m.accessors[a];
    const std::string name = "accessor " + std::to_string(a);
    const std::size_t bytes = gltfComponentBytes(ac.componentType) * gltfComponents(ac.type);
    if (bytes == 0) return name + " has an unknown component or element type";
    if (ac.sparse.isSparse) return name + " is sparse (the exporter writes none)";
    if (!in(ac.bufferView, m.bufferViews.size())) return name + " names no bufferView";
    const auto& bv = m.bufferViews[std::size_t(ac.bufferView)];
    const std::size_t stride = bv.byteStride ? bv.byteStride : bytes;
    if (stride < bytes) return name + " has a stride shorter than its element";
    if (ac.count == 0) continue;
    if (ac.byteOffset > bv.byteLength || ac.count - 1 > (bv.byteLength - ac.byteOffset) / stride ||
        bytes > bv.byteLength - ac.byteOffset - (ac.count - 1) * stride)
      return name + " reaches past the end of its bufferView";
  }
  for (std::size_t i = 0; i < m.meshes.size(); ++i)
    for (const auto& p : m.meshes[i].primitives) {
      const std::string name = "mesh " + std::to_string(i);
      for (const auto& [attr, a] : p.attributes)
        if (!in(a, m.accessors.size())) return name + " attribute " + attr + " names no accessor";
      if (p.indices != -1 && !in(p.indices, m.accessors.size())) return name + " indices name no accessor";
      for (const auto& t : p.targets)
        for (const auto& [attr, a] : t)
          if (!in(a, m.accessors.size())) return name + " target " + attr + " names no accessor";
    }
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    if (m.nodes[i].mesh != -1 && !in(m.nodes[i].mesh, m.meshes.size())) return "node " + std::to_string(i) + " names no mesh";
  for (std::size_t i = 0; i < m.animations.size(); ++i) {
    const auto& an = m.animations[i];
    const std::string name = "animation " + std::to_string(i);
    for (const auto& s : an.samplers)
      if (!in(s.input, m.accessors.size()) || !in(s.output, m.accessors.size())) return name + " sampler names no accessor";
    for (const auto& c : an.channels) {
      if (!in(c.sampler, an.samplers.size())) return name + " channel names no sampler";
      if (!in(c.target_node, m.nodes.size())) return name + " channel names no node";
      const auto& s = an.samplers[std::size_t(c.sampler)];
      const std::size_t keys = m.accessors[std::size_t(s.input)].count, out = m.accessors[std::size_t(s.output)].count;
      std::size_t per = 1;
      if (c.target_path == "weights") {
        const int mesh = m.nodes[std::size_t(c.target_node)].mesh;
        if (!in(mesh, m.meshes.size()) || m.meshes[std::size_t(mesh)].primitives.empty())
          return name + " animates the weights of a node without a mesh";
        per = m.meshes[std::size_t(mesh)].primitives[0].targets.size();
      }
      if (keys == 0 || per == 0 || out / per != keys || out % per != 0)
        return name + " channel " + c.target_path + " has " + std::to_string(out) + " outputs for " + std::to_string(keys) + " keys";
    }
  }
  for (std::size_t i = 0; i < m.images.size(); ++i) {
    const auto& im = m.images[i];
    if (im.bufferView != -1 && !in(im.bufferView, m.bufferViews.size())) return "image " + std::to_string(i) + " names no bufferView";
    if (!im.image.empty() &&
        (im.width <= 0 || im.height <= 0 || im.component <= 0 || im.bits <= 0 ||
         std::uint64_t(im.width) * std::uint64_t(im.height) * std::uint64_t(im.component) * std::uint64_t((im.bits + 7) / 8) !=
             im.image.size()))
      return "image " + std::to_string(i) + " has pixels that do not fit its size";
  }
  return {};
}

// "" if the bytes are a GLB 2 container whose JSON's bufferViews all fit their buffers.
inline std::string glbFileProblem(const unsigned char* data, std::size_t size) {
  auto u32 = [&](std::size_t at) {
    return std::uint32_t(data[at]) | std::uint32_t(data[at + 1]) << 8 | std::uint32_t(data[at + 2]) << 16 |
           std::uint32_t(data[at + 3]) << 24;
  };
  if (size < 20 || std::memcmp(data, "glTF", 4) != 0) return "not a GLB file";
  if (u32(4) != 2) return "GLB version " + std::to_string(u32(4)) + ", not 2";
  if (u32(8) != size) return "GLB length " + std::to_string(u32(8)) + " is not the file's " + std::to_string(size) + " bytes";
  const std::size_t jsonLength = u32(12);
  if (u32(16) != 0x4E4F534Au || jsonLength > size - 20) return "no JSON chunk that fits the file";
  std::size_t binLength = 0;
  bool hasBin = false;
  if (const std::size_t next = 20 + jsonLength; next < size) {
    if (size - next < 8 || u32(next + 4) != 0x004E4942u || u32(next) > size - next - 8) return "a second chunk that is not a BIN chunk inside the file";
    binLength = u32(next);
    hasBin = true;
  }
  const auto j = nlohmann::json::parse(data + 20, data + 20 + jsonLength, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return "its JSON chunk does not parse";
  auto count = [](const nlohmann::json& v) -> std::int64_t {  // a non-negative integer, else -1
    if (v.is_number_unsigned()) return v.get<std::uint64_t>() < (std::uint64_t(1) << 62) ? std::int64_t(v.get<std::uint64_t>()) : -1;
    if (v.is_number_integer()) return v.get<std::int64_t>() >= 0 ? v.get<std::int64_t>() : -1;
    return -1;
  };
  std::vector<std::int64_t> bufferBytes;
  if (j.contains("buffers")) {
    if (!j["buffers"].is_array()) return "buffers is not an array";
    for (const auto& b : j["buffers"]) {
      if (!b.is_object()) return "a buffer is not an object";
      if (b.contains("uri")) return "a buffer names an external file or data URI (the exporter embeds its one buffer)";
      const std::int64_t n = b.contains("byteLength") ? count(b["byteLength"]) : -1;
      if (n < 0) return "a buffer without a valid byteLength";
      bufferBytes.push_back(n);
    }
    if (bufferBytes.size() > 1) return "more than the one embedded buffer";
    if (!bufferBytes.empty() && (!hasBin || std::uint64_t(bufferBytes[0]) > binLength))
      return "buffer 0 is longer than the BIN chunk";
  }
  if (j.contains("bufferViews")) {
    if (!j["bufferViews"].is_array()) return "bufferViews is not an array";
    std::size_t i = 0;
    for (const auto& v : j["bufferViews"]) {
      const std::string name = "bufferView " + std::to_string(i++);
      if (!v.is_object() || !v.contains("buffer") || !v.contains("byteLength")) return name + " lacks buffer or byteLength";
      const std::int64_t b = count(v["buffer"]), length = count(v["byteLength"]);
      const std::int64_t offset = v.contains("byteOffset") ? count(v["byteOffset"]) : 0;
      if (b < 0 || std::size_t(b) >= bufferBytes.size()) return name + " names no buffer";
      if (length < 0 || offset < 0 || offset > bufferBytes[std::size_t(b)] || length > bufferBytes[std::size_t(b)] - offset)
        return name + " reaches past the end of its buffer";
    }
  }
  return {};
}

// The export test's reader: glbFileProblem, then tinygltf. False (and *err) if either refuses.
inline bool loadGlb(tinygltf::TinyGLTF& loader, tinygltf::Model& m, const std::vector<unsigned char>& bytes, std::string* err,
                    std::string* warn) {
  if (const std::string p = glbFileProblem(bytes.data(), bytes.size()); !p.empty()) {
    *err = p;
    return false;
  }
  return loader.LoadBinaryFromMemory(&m, err, warn, bytes.data(), static_cast<unsigned int>(bytes.size()), "");
}

}  // namespace fc::testing
