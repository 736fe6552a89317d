#pragma once
// A take made without a camera: the built-in avatar's rig (constant widths, as `facecloner
// clone` rigs it), expressions from the expression field's feature truth (δv in IODs, head
// frame) and a turning, moving head, turned into the rig's centre displacements and the
// avatar's rigid transform exactly as the cloning pipeline does (Retargeter). Frames at an
// uneven ~30 fps, as a live take has them.
#include "core/clone/retargeter.h"
#include "core/export/take.h"
#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/rig/seed_correspondences.h"
#include "core/rig/update_rig.h"
#include "core/synth/expression_field.h"
#include "core/synth/feature_vertices.h"

#include <cmath>
#include <memory>

namespace fc::testing {

struct TakeFixture {
  AvatarMesh mesh;
  Rig rig;
  std::unique_ptr<Retargeter> retargeter;
  Take take;

  explicit TakeFixture(int frames = 24) {
    const auto path = builtinAvatarPath();
    mesh = loadAvatarMesh(path);
    rig = makeRig(mesh, path.string(), seedCorrespondences(mesh.vertexCount(), landmarksPathFor(path)), WidthRule::Constant);
    retargeter = std::make_unique<Retargeter>(rig, mesh);
    const ExpressionField field(mesh.positions());
    const auto features = featureVertices(landmarksPathFor(path), mesh.vertexCount());
    const auto& names = ExpressionField::names();
    take.meshHash = rig.mesh.hash;
    take.featureCount = rig.featureCount();
    HeadPose neutral;
    neutral.translation = {0, 0, 600};
    for (int i = 0; i < frames; ++i) {
      const double s = 0.5 + 0.5 * std::sin(0.7 * i);  // each expression's strength sweeps 0..1
      TakeFrame f;
      f.timeSec = 10.0 + i / 30.0 + 0.004 * std::sin(3.0 * i);  // uneven, not from 0
      f.status = "tracked";
      f.dv = expressionFeatureTruth(field, features, {{names[size_t(i) % names.size()], s}});
      f.pose = HeadPose::fromEuler({25 * std::sin(0.3 * i), 12 * std::sin(0.5 * i + 1), 8 * std::sin(0.4 * i)},
                                   neutral.translation + Eigen::Vector3d(20 * std::sin(0.2 * i), 5.0 * i / frames, 0));
      f.displacements = retargeter->centreDisplacements(f.dv, {});
      f.avatarTransform = retargeter->avatarTransform(f.pose, neutral, 90.0, false);
      take.frames.push_back(f);
    }
  }
};

}  // namespace fc::testing
