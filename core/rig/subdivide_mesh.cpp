#include "core/rig/subdivide_mesh.h"

#include <OpenMesh/Tools/Subdivider/Uniform/LoopT.hh>

#include <stdexcept>

namespace fc {

AvatarMesh loopSubdivide(const AvatarMesh& in, int levels) {
  if (levels < 0) throw std::invalid_argument("loopSubdivide: negative level count");
  AvatarMesh out;
  out.mesh = in.mesh;
  OpenMesh::Subdivider::Uniform::LoopT<TriMesh> loop;
  loop.attach(out.mesh);
  loop(size_t(levels));
  loop.detach();
  out.mesh.update_normals();
  out.hasTexCoords = false;
  return out;
}

}  // namespace fc
