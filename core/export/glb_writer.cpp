#include "core/export/glb_writer.h"

#include "core/export/morph_targets.h"
#include "core/mesh/atomic_file.h"

#include <tiny_gltf.h>

#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fc {
namespace {

// Appends bytes to buffer 0 (4-byte aligned, as glTF wants for float accessors) and returns
// a new buffer view over them.
int addView(tinygltf::Model& m, const void* data, size_t bytes, int target = 0) {
  auto& buf = m.buffers[0].data;
  while (buf.size() % 4) buf.push_back(0);
  tinygltf::BufferView v;
  v.buffer = 0;
  v.byteOffset = buf.size();
  v.byteLength = bytes;
  if (target) v.target = target;
  const auto* p = static_cast<const unsigned char*>(data);
  buf.insert(buf.end(), p, p + bytes);
  m.bufferViews.push_back(v);
  return int(m.bufferViews.size() - 1);
}

// A float accessor of `count` elements of `components` (1 SCALAR, 2 VEC2, 3 VEC3, 4 VEC4).
// withBounds: min/max per component (required for POSITION and animation inputs).
int addFloats(tinygltf::Model& m, const std::vector<float>& v, int components, bool withBounds, int target = 0) {
  tinygltf::Accessor a;
  a.bufferView = addView(m, v.data(), v.size() * sizeof(float), target);
  a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  a.count = v.size() / size_t(components);
  static const int kType[] = {0, TINYGLTF_TYPE_SCALAR, TINYGLTF_TYPE_VEC2, TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4};
  a.type = kType[components];
  if (withBounds && a.count > 0) {
    a.minValues.assign(size_t(components), 1e300);
    a.maxValues.assign(size_t(components), -1e300);
    for (size_t i = 0; i < v.size(); ++i) {
      auto& lo = a.minValues[i % size_t(components)];
      auto& hi = a.maxValues[i % size_t(components)];
      lo = std::min(lo, double(v[i]));
      hi = std::max(hi, double(v[i]));
    }
  }
  m.accessors.push_back(a);
  return int(m.accessors.size() - 1);
}

std::vector<float> flat(const PositionsF& p) { return std::vector<float>(p.data(), p.data() + p.size()); }

std::string mimeTypeOf(const std::filesystem::path& image) {
  std::string ext = image.extension().string();
  for (auto& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".png") return "image/png";
  if (ext == ".jpg" || ext == ".jpeg") return "image/jpeg";
  return "";  // glTF allows only PNG and JPEG: other textures are left out
}

void addTexture(tinygltf::Model& m, const AvatarMesh& mesh, tinygltf::Material& mat) {
  if (mesh.texturePath.empty() || !mesh.hasTexCoords) return;
  const std::string mime = mimeTypeOf(mesh.texturePath);
  std::ifstream in(mesh.texturePath, std::ios::binary);
  if (mime.empty() || !in) return;
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string bytes = ss.str();
  tinygltf::Image img;
  img.name = mesh.texturePath.stem().string();
  img.mimeType = mime;
  img.bufferView = addView(m, bytes.data(), bytes.size());
  m.images.push_back(img);
  tinygltf::Sampler s;
  s.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
  s.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR;
  m.samplers.push_back(s);
  tinygltf::Texture t;
  t.source = int(m.images.size() - 1);
  t.sampler = int(m.samplers.size() - 1);
  m.textures.push_back(t);
  mat.pbrMetallicRoughness.baseColorTexture.index = int(m.textures.size() - 1);
}

}  // namespace

void writeTakeGlb(const Take& take, const AvatarMesh& mesh, const RbfDeformer& deformer,
                  const std::vector<std::string>& centreNames, const std::filesystem::path& path) {
  if (take.frames.empty()) throw std::runtime_error("the take has no frames");
  if (deformer.vertexCount() != mesh.vertexCount() || deformer.featureCount() != take.featureCount)
    throw std::runtime_error("the take, the rig and the mesh do not belong together");
  const MorphTargetSet morph = morphTargetsFor(take, centreNames);

  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = "Face Cloner Studio";
  m.buffers.resize(1);

  // The rest avatar: one primitive, the mesh's own vertex order (PC2 and tests rely on it).
  tinygltf::Primitive prim;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  prim.attributes["POSITION"] = addFloats(m, flat(deformer.restF()), 3, true, TINYGLTF_TARGET_ARRAY_BUFFER);
  if (mesh.hasTexCoords) {
    std::vector<float> uv;
    uv.reserve(size_t(mesh.vertexCount()) * 2);
    for (const auto& vh : mesh.mesh.vertices()) {
      const auto t = mesh.mesh.texcoord2D(vh);
      uv.push_back(t[0]);
      uv.push_back(1.0f - t[1]);  // glTF's v runs down the image, OBJ's up
    }
    prim.attributes["TEXCOORD_0"] = addFloats(m, uv, 2, false, TINYGLTF_TARGET_ARRAY_BUFFER);
  }
  std::vector<uint32_t> idx;
  idx.reserve(size_t(mesh.faceCount()) * 3);
  for (const auto& fh : mesh.mesh.faces())
    for (const auto& vh : mesh.mesh.fv_range(fh)) idx.push_back(uint32_t(vh.idx()));
  {
    tinygltf::Accessor a;
    a.bufferView = addView(m, idx.data(), idx.size() * sizeof(uint32_t), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    a.count = idx.size();
    a.type = TINYGLTF_TYPE_SCALAR;
    m.accessors.push_back(a);
    prim.indices = int(m.accessors.size() - 1);
  }
  tinygltf::Material mat;
  mat.name = "avatar";
  mat.doubleSided = true;
  mat.pbrMetallicRoughness.metallicFactor = 0;
  addTexture(m, mesh, mat);
  m.materials.push_back(mat);
  prim.material = 0;

  tinygltf::Value::Array names;
  for (size_t t = 0; t < morph.targets.size(); ++t) {
    prim.targets.push_back({{"POSITION", addFloats(m, flat(morph.offsets(deformer, int(t))), 3, true)}});
    names.emplace_back(morph.targets[t].name);
  }
  tinygltf::Mesh gm;
  gm.name = "avatar";
  gm.primitives.push_back(prim);
  gm.weights.assign(morph.targets.size(), 0.0);
  if (!names.empty()) gm.extras = tinygltf::Value(tinygltf::Value::Object{{"targetNames", tinygltf::Value(names)}});
  m.meshes.push_back(gm);

  tinygltf::Node node;
  node.name = "avatar";
  node.mesh = 0;
  m.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.name = "take";
  scene.nodes = {0};
  m.scenes.push_back(scene);
  m.defaultScene = 0;

  // The animation: one time axis for the weights and the head.
  std::vector<float> times, translation, rotation, weights;
  const double t0 = take.frames.front().timeSec;
  for (size_t i = 0; i < take.frames.size(); ++i) {
    const TakeFrame& f = take.frames[i];
    const float t = float(f.timeSec - t0);
    if (!times.empty() && !(t > times.back()))
      throw std::runtime_error("take frame " + std::to_string(i) + ": times must increase");
    times.push_back(t);
    const Eigen::Vector3d tr = f.avatarTransform.translation();
    const Eigen::Quaterniond q(f.avatarTransform.rotation());
    for (int c = 0; c < 3; ++c) translation.push_back(float(tr[c]));
    for (double v : {q.x(), q.y(), q.z(), q.w()}) rotation.push_back(float(v));  // glTF: x y z w
    for (Eigen::Index t2 = 0; t2 < morph.weights.cols(); ++t2) weights.push_back(morph.weights(Eigen::Index(i), t2));
  }
  tinygltf::Animation anim;
  anim.name = "take";
  const int input = addFloats(m, times, 1, true);
  auto channel = [&](const std::vector<float>& out, int components, const char* pathName) {
    tinygltf::AnimationSampler s;
    s.input = input;
    s.output = addFloats(m, out, components, false);
    s.interpolation = "LINEAR";
    anim.samplers.push_back(s);
    tinygltf::AnimationChannel c;
    c.sampler = int(anim.samplers.size() - 1);
    c.target_node = 0;
    c.target_path = pathName;
    anim.channels.push_back(c);
  };
  channel(translation, 3, "translation");
  channel(rotation, 4, "rotation");
  if (!morph.targets.empty()) channel(weights, 1, "weights");
  m.animations.push_back(anim);

  tinygltf::TinyGLTF writer;
  std::ostringstream out;
  if (!writer.WriteGltfSceneToStream(&m, out, false, true)) throw std::runtime_error("tinygltf could not serialise the take");
  writeFileAtomically(path, out.str());
}

}  // namespace fc
