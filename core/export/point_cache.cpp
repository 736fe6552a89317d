#include "core/export/point_cache.h"

#include "core/mesh/atomic_file.h"
#include "core/mesh/save_avatar_mesh.h"

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

namespace fc {
namespace {

template <typename T>
void put(std::string& out, T v) {
  static_assert(sizeof(T) == 4, "PC2 fields are 4 bytes");
  char b[4];
  std::memcpy(b, &v, 4);  // x86 and ARM Linux are little-endian, as PC2 is
  out.append(b, 4);
}

}  // namespace

PositionsF posedTakeFrame(const TakeFrame& f, const RbfDeformer& deformer) {
  PositionsF p;
  deformer.deform(f.displacements, p);
  const Eigen::Matrix3f R = f.avatarTransform.linear().cast<float>();
  const Eigen::RowVector3f t = f.avatarTransform.translation().cast<float>().transpose();
  return ((p * R.transpose()).rowwise() + t).eval();
}

void writeTakePc2(const Take& take, const RbfDeformer& deformer, const std::filesystem::path& path) {
  if (take.frames.empty()) throw std::runtime_error("the take has no frames");
  const int n = deformer.vertexCount();
  std::string out;
  out.reserve(32 + take.frames.size() * size_t(n) * 12);
  out.append("POINTCACHE2", 12);  // with its terminating NUL
  put<int32_t>(out, 1);
  put<int32_t>(out, n);
  put<float>(out, 0.0f);
  put<float>(out, 1.0f);
  put<int32_t>(out, int32_t(take.frames.size()));
  for (const TakeFrame& f : take.frames) {
    if (f.displacements.rows() != deformer.featureCount()) throw std::runtime_error("a take frame lacks displacements");
    const PositionsF p = posedTakeFrame(f, deformer);
    out.append(reinterpret_cast<const char*>(p.data()), size_t(p.size()) * sizeof(float));  // row-major x y z
  }
  writeFileAtomically(path, out);
}

void writeRestObj(const AvatarMesh& mesh, const std::filesystem::path& path) { saveAvatarMesh(mesh, path); }

}  // namespace fc
