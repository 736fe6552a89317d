#include "core/synth/expression_field.h"

#include "core/features/feature_points.h"
#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fc {
namespace {

const AvatarMesh& astronaut() {
  static const AvatarMesh m = loadAvatarMesh(builtinAvatarPath("astronaut_face"));
  return m;
}

// The face frame the header documents (x along the eyes, z forward, y up), as the test's
// own reading of it: the amounts are checked in it.
Eigen::Matrix3d faceAxes(const Positions& p) {
  const Eigen::Vector3d ex = (p.row(263) - p.row(33)).transpose().normalized();
  const Eigen::Vector3d ez = (Eigen::Vector3d::UnitZ() - ex.z() * ex).normalized();
  Eigen::Matrix3d a;
  a << ex, ez.cross(ex), ez;
  return a;
}

// Vertex v's displacement in the face frame, in IOD.
Eigen::Vector3d faceMove(const ExpressionField& f, const Positions& d, int v) {
  return faceAxes(f.rest()).transpose() * d.row(v).transpose() / f.interOcular();
}

double iodMove(const ExpressionField& f, const Positions& d, int v) { return d.row(v).norm() / f.interOcular(); }

constexpr int kEyeCornersAndLids[] = {33, 133, 362, 263, 159, 145, 386, 374};

// The rest surface's normal at a vertex: the area-weighted mean of its triangles' normals.
Eigen::Vector3d restNormal(const AvatarMesh& m, int vertex) {
  const Positions p = m.positions();
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (const auto fh : m.mesh.faces()) {
    int v[3], k = 0;
    for (const auto vh : m.mesh.fv_range(fh)) v[k++] = vh.idx();
    if (v[0] != vertex && v[1] != vertex && v[2] != vertex) continue;
    n += Eigen::Vector3d((p.row(v[1]) - p.row(v[0])).cross(p.row(v[2]) - p.row(v[0])).transpose());
  }
  return n.normalized();
}

bool onLips(int v) {
  for (const char* g : {"lipsUpperOuter", "lipsLowerOuter", "lipsUpperInner", "lipsLowerInner", "lipsUpperSemiOuter",
                        "lipsLowerSemiOuter", "lipsUpperSemiInner", "lipsLowerSemiInner"})
    for (int i : builtinFaceMeshLandmarks().group(g))
      if (i == v) return true;
  return false;
}

int nearestSkinVertex(const Positions& p, const Eigen::RowVector3d& at) {
  int best = -1;
  for (int i = 0; i < kFaceMeshVertexCount; ++i)
    if (!onLips(i) && (best < 0 || (p.row(i) - at).norm() < (p.row(best) - at).norm())) best = i;
  return best;
}

// A face with other proportions: narrower, longer, deeper, rolled 8° and moved.
Positions otherFace(const Positions& rest) {
  const Eigen::Matrix3d scale = Eigen::Vector3d(0.85, 1.15, 1.2).asDiagonal();
  const Eigen::Matrix3d roll = Eigen::AngleAxisd(8 * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Positions p = rest * (roll * scale).transpose() * 0.7;
  p.rowwise() += Eigen::RowVector3d(12, -30, 5);
  return p;
}

TEST(ExpressionField, JawOpenDropsTheLowerLipThirtyPercentIodAndNotTheEyes) {
  const ExpressionField f(astronaut().positions());
  const Positions d = f.displacement("jaw_open", 1);
  const Eigen::Vector3d lip = faceMove(f, d, 17);
  EXPECT_NEAR(-lip.y(), 0.30, 0.015);
  EXPECT_LT(lip.z(), 0);                 // the chin swings back as it drops
  EXPECT_GT(-faceMove(f, d, 152).y(), 0.15);  // the chin goes with the jaw (nearer the axis)
  for (int v : kEyeCornersAndLids) EXPECT_LT(iodMove(f, d, v), 0.005) << "vertex " << v;
  // Lips part: the inner lip centres separate by more than the drop (the upper lip lifts).
  const double part = faceMove(f, d, 13).y() - faceMove(f, d, 14).y();
  EXPECT_GT(part, 0.30);
  EXPECT_LT(part, 0.36);
  EXPECT_GT(faceMove(f, d, 0).y(), 0.01);  // upper lip up a little ...
  EXPECT_LT(faceMove(f, d, 0).y(), 0.04);
  // ... the corners a part of the way down, and toward the midline.
  for (int v : {61, 291}) {
    EXPECT_LT(faceMove(f, d, v).y(), -0.05);
    EXPECT_GT(faceMove(f, d, v).y(), -0.2);
  }
  EXPECT_GT(faceMove(f, d, 61).x(), 0);
  EXPECT_LT(faceMove(f, d, 291).x(), 0);
}

TEST(ExpressionField, JawDropIsLinearInStrength) {
  const ExpressionField f(astronaut().positions());
  for (double s : {0.25, 0.5, 0.75}) EXPECT_NEAR(-faceMove(f, f.displacement("jaw_open", s), 17).y(), 0.30 * s, 1e-9);
}

TEST(ExpressionField, SmileMovesTheCornersOutAndUpAlongTheCheek) {
  const ExpressionField f(astronaut().positions());
  const Positions d = f.displacement("smile", 1);
  const Eigen::Vector3d r = faceMove(f, d, 61), l = faceMove(f, d, 291);
  EXPECT_NEAR(r.x(), -0.06, 0.003);
  EXPECT_NEAR(l.x(), 0.06, 0.003);
  EXPECT_NEAR(r.y(), 0.05, 0.0025);
  EXPECT_NEAR(l.y(), 0.05, 0.0025);
  // Along the surface: each corner's move lies within 20° of the face's tangent plane there.
  for (int v : {61, 291}) {
    const Eigen::Vector3d n = restNormal(astronaut(), v), m = d.row(v).transpose();
    EXPECT_LT(std::abs(n.dot(m)), std::sin(20 * M_PI / 180) * m.norm()) << v;
  }
  EXPECT_GT(faceMove(f, d, 205).y(), 0.02);  // cheeks raised
  EXPECT_GT(faceMove(f, d, 425).y(), 0.02);
  // The nasolabial region (skin halfway from corner to nose wing) follows, less than fully.
  for (auto [corner, ala] : {std::pair{61, 98}, std::pair{291, 327}}) {
    const int v = nearestSkinVertex(f.rest(), 0.5 * (f.rest().row(corner) + f.rest().row(ala)));
    const double share = iodMove(f, d, v) / iodMove(f, d, corner);
    EXPECT_GT(share, 0.3) << v;
    EXPECT_LT(share, 1.0) << v;
  }
  for (int v : kEyeCornersAndLids) EXPECT_LT(iodMove(f, d, v), 0.005) << "vertex " << v;
  EXPECT_LT(iodMove(f, d, 17), 0.02);  // the lower lip centre barely moves
}

TEST(ExpressionField, BrowRaiseLiftsBrowsAndForeheadNotTheEyes) {
  const ExpressionField f(astronaut().positions());
  const Positions d = f.displacement("brow_raise", 1);
  for (int v : {70, 105, 107, 336, 334, 300}) {
    const double up = faceMove(f, d, v).y();
    EXPECT_GE(up, 0.07) << v;
    EXPECT_LE(up, 0.08) << v;
  }
  const double forehead = faceMove(f, d, 151).y();  // mid forehead: lifted, less than the brows
  EXPECT_GT(forehead, 0.03);
  EXPECT_LT(forehead, 0.075);
  for (int v : kEyeCornersAndLids) EXPECT_LT(iodMove(f, d, v), 0.002) << "vertex " << v;
  for (int v : {1, 61, 291, 17}) EXPECT_EQ(iodMove(f, d, v), 0) << "vertex " << v;
}

TEST(ExpressionField, BrowDownLowersAndGathersTheInnerBrows) {
  const ExpressionField f(astronaut().positions());
  const Positions d = f.displacement("brow_down", 1);
  EXPECT_NEAR(faceMove(f, d, 105).y(), -0.04, 0.002);
  EXPECT_GT(faceMove(f, d, 107).x(), 0.01);   // right inner end toward the midline (+x)
  EXPECT_LT(faceMove(f, d, 336).x(), -0.01);  // left inner end toward it (−x)
  for (int v : kEyeCornersAndLids) EXPECT_LT(iodMove(f, d, v), 0.002) << "vertex " << v;
}

TEST(ExpressionField, PuckerPushesTheLipsForwardAndNarrowsTheMouth) {
  const ExpressionField f(astronaut().positions());
  const Positions rest = f.rest();
  const Positions d = f.displacement("pucker", 1);
  const Positions p = rest + d;
  for (int v : {0, 17, 13, 14}) EXPECT_NEAR(faceMove(f, d, v).z(), 0.06, 1e-9) << v;
  const double before = (rest.row(291) - rest.row(61)).norm() / f.interOcular();
  const double after = (p.row(291) - p.row(61)).norm() / f.interOcular();
  EXPECT_NEAR(before - after, 0.14, 0.007);
  for (int v : kEyeCornersAndLids) EXPECT_LT(iodMove(f, d, v), 0.002) << "vertex " << v;
}

TEST(ExpressionField, BlinkClosesTheUpperLidsOntoTheLowerLids) {
  const ExpressionField f(astronaut().positions());
  const Positions rest = f.rest();
  const Positions p = rest + f.displacement("blink", 1);
  const Eigen::Matrix3d a = faceAxes(rest);
  for (auto [up, low] : {std::pair{159, 145}, std::pair{386, 374}}) {
    const double gap0 = (a.transpose() * (rest.row(up) - rest.row(low)).transpose()).y();
    const double gap1 = (a.transpose() * (p.row(up) - p.row(low)).transpose()).y();
    ASSERT_GT(gap0, 0);
    EXPECT_LT(std::abs(gap1), 0.1 * gap0) << up;
    EXPECT_LT((p.row(up) - rest.row(up)).norm(), 1.1 * gap0);  // down by about the gap, no more
  }
  const Positions d = p - rest;
  for (int v : {33, 133, 362, 263}) EXPECT_LT(iodMove(f, d, v), 1e-9) << "vertex " << v;
  for (int v : {70, 105, 107, 336, 334, 300, 1, 17}) EXPECT_LT(iodMove(f, d, v), 0.005) << "vertex " << v;
}

TEST(ExpressionField, CombinedIsTheSumOfTheParts) {
  const ExpressionField f(astronaut().positions());
  const std::vector<ExpressionAmount> mix{{"jaw_open", 0.6}, {"smile", 1}, {"brow_raise", 0.5}, {"blink", 0.3}};
  Positions sum = Positions::Zero(kFaceMeshVertexCount, 3);
  for (const auto& a : mix) sum += f.displacement(a.name, a.strength);
  EXPECT_LT((f.displacement(mix) - sum).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((f.deformed(mix) - f.rest() - sum).cwiseAbs().maxCoeff(), 1e-9);
}

// Each expression keeps the surface a surface: no front-facing triangle turns over, and no
// edge is stretched or squeezed to less than a third or more than three times its length
// The eye-opening triangles (all three corners on a lid margin) are left out: a blink
// closes them to nothing by design, the lid covering the eye.
TEST(ExpressionField, NoExpressionFoldsTheSurface) {
  const AvatarMesh& m = astronaut();
  const ExpressionField f(m.positions());
  const Positions rest = f.rest();
  std::vector<char> margin(kFaceMeshVertexCount, 0);
  for (const char* g : {"rightEyeUpper0", "rightEyeLower0", "leftEyeUpper0", "leftEyeLower0"})
    for (int i : builtinFaceMeshLandmarks().group(g)) margin[size_t(i)] = 1;
  auto eyeOpening = [&](int v) { return margin[size_t(v)] != 0; };
  for (const auto& name : ExpressionField::names()) {
    const Positions p = rest + f.displacement(name, 1);
    int flipped = 0, front = 0;
    double worstRatio = 1;
    for (const auto fh : m.mesh.faces()) {
      int v[3], k = 0;
      for (const auto vh : m.mesh.fv_range(fh)) v[k++] = vh.idx();
      if (eyeOpening(v[0]) && eyeOpening(v[1]) && eyeOpening(v[2])) continue;
      auto normal = [&](const Positions& q) {
        return Eigen::Vector3d((q.row(v[1]) - q.row(v[0])).cross(q.row(v[2]) - q.row(v[0])).transpose());
      };
      const Eigen::Vector3d n0 = normal(rest), n1 = normal(p);
      if (n0.normalized().z() > 0.3) {
        ++front;
        if (n0.dot(n1) <= 0) ++flipped;
      }
      for (int e = 0; e < 3; ++e) {
        const double l0 = (rest.row(v[e]) - rest.row(v[(e + 1) % 3])).norm();
        const double l1 = (p.row(v[e]) - p.row(v[(e + 1) % 3])).norm();
        worstRatio = std::max({worstRatio, l1 / l0, l0 / l1});
      }
    }
    EXPECT_GT(front, 500);
    EXPECT_EQ(flipped, 0) << name;
    EXPECT_LT(worstRatio, 3.0) << name;
  }
}

TEST(ExpressionField, AmountsHoldInIodOnAFaceWithOtherProportions) {
  const Positions other = otherFace(astronaut().positions());
  const ExpressionField f(other);
  EXPECT_NEAR(f.interOcular(), 0.7 * (astronaut().positions().row(263) - astronaut().positions().row(33))
                                         .cwiseProduct(Eigen::RowVector3d(0.85, 1.15, 1.2)).norm(), 1e-6);
  EXPECT_NEAR(-faceMove(f, f.displacement("jaw_open", 1), 17).y(), 0.30, 0.015);
  const Positions smile = f.displacement("smile", 1);
  EXPECT_NEAR(faceMove(f, smile, 291).x(), 0.06, 0.003);
  EXPECT_NEAR(faceMove(f, smile, 291).y(), 0.05, 0.0025);
  EXPECT_NEAR(faceMove(f, smile, 61).x(), -0.06, 0.003);
  const Positions brow = f.displacement("brow_raise", 1);
  for (int v : {70, 300}) EXPECT_NEAR(faceMove(f, brow, v).y(), 0.075, 0.005) << v;
  for (const auto& name : ExpressionField::names()) {
    if (name == "blink") continue;  // blink moves the lids, by design
    const Positions d = f.displacement(name, 1);
    for (int v : {33, 263, 133, 362}) EXPECT_LT(iodMove(f, d, v), 0.005) << name << " vertex " << v;
  }
}

TEST(ExpressionField, FeatureTruthIsTheFeatureVerticesMoveInHeadFrameIod) {
  const ExpressionField f(astronaut().positions());
  const auto features = featureVertices(builtinAvatarPath("astronaut_face").parent_path() / "landmarks.json", 468);
  const std::vector<ExpressionAmount> mix{{"jaw_open", 1}, {"smile", 0.5}};
  const auto t = expressionFeatureTruth(f, features, mix);
  ASSERT_EQ(t.rows(), int(extendedFeaturePoints().size()));
  const int lowerLip = *findFeaturePoint("lower_lip_outer_mid");
  EXPECT_NEAR(t(lowerLip, 1), 0.30, 0.02);  // head frame: y down
  EXPECT_GT(t(lowerLip, 2), 0);             // ... and z away from the camera: back
  const Positions d = f.displacement(mix);
  for (const auto& fv : features) {
    const int k = *findFeaturePoint(fv.name);
    const Eigen::RowVector3d mesh(d(fv.vertex, 0), -d(fv.vertex, 1), -d(fv.vertex, 2));
    EXPECT_LT((t.row(k) - mesh / f.interOcular()).norm(), 1e-12) << fv.name;
  }
  for (int k : {kRightEyeOuter, kLeftEyeOuter}) EXPECT_LT(t.row(k).norm(), 0.005);
  // Points the list does not name stay zero.
  const auto none = expressionFeatureTruth(f, {}, mix);
  EXPECT_EQ(none.cwiseAbs().maxCoeff(), 0);
}

TEST(ExpressionField, RefusesUnknownNamesAndOtherTopologies) {
  const ExpressionField f(astronaut().positions());
  EXPECT_THROW(f.displacement("wink", 1), std::invalid_argument);
  EXPECT_THROW(ExpressionField(Positions::Zero(100, 3)), std::invalid_argument);
}

}  // namespace
}  // namespace fc
