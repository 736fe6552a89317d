// The trackers on short synthetic sequences with exact ground truth (the astronaut face
// projected by synthetic_face_sequence.h at 320×240): error bounds, occlusion rollback,
// loss and recovery. Bounds are the measured figures with a margin (docs/head-pose.md has
// the measurements), so a regression in accuracy fails here.
#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/track/cylinder_head_tracker.h"
#include "core/track/feature_head_tracker.h"
#include "core/track/synthetic_evaluation.h"

#include <gtest/gtest.h>

namespace fc {
namespace {

constexpr double kAstronautWidthMm = 135;  // the mesh's width: the scale the trackers assume here

struct Fixture {
  PinholeCamera cam = PinholeCamera::forImage(320, 240);
  ProjectedFace face = makeProjectedFace(loadAvatarMesh(builtinAvatarPath()));
  cv::Mat background = trackingTestBackground(cv::Size(320, 240));
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

// The box here is the projected mesh's bounding box (faceBoxAt), not a detector's: the
// cylinder spans the silhouette share of it, whose width is that share of the mesh's.
std::unique_ptr<HeadTracker> chm(ChmOptions o = {}) {
  o.boxWidthShare = kSilhouetteBoxCylinderShare;
  o.faceWidthMm = kSilhouetteBoxCylinderShare * kAstronautWidthMm;
  return std::make_unique<CylinderHeadTracker>(fixture().cam, o);
}
std::unique_ptr<HeadTracker> features() {
  FeatureOptions o;
  o.boxWidthShare = kSilhouetteBoxCylinderShare;
  o.faceWidthMm = kSilhouetteBoxCylinderShare * kAstronautWidthMm;
  return std::make_unique<FeatureHeadTracker>(fixture().cam, o);
}

CaseRun run(HeadTracker& t, const SyntheticCase& c) {
  const Fixture& f = fixture();
  return runSyntheticCase(t, c, f.face, f.cam, f.background);
}

SyntheticCase scripted(const std::string& name, int frames) {
  return makeSyntheticCase(name, fixture().face, fixture().cam, frames);
}

TEST(HeadTrackerFactory, MakesBothMethodsAndRejectsOthers) {
  const PinholeCamera cam = PinholeCamera::forImage(320, 240);
  EXPECT_EQ(makeHeadTracker("chm", cam)->name(), "chm");
  EXPECT_EQ(makeHeadTracker("features", cam)->name(), "features");
  EXPECT_THROW(makeHeadTracker("kalman", cam), std::invalid_argument);
  EXPECT_STREQ(toString(TrackStatus::Recovered), "recovered");
}

TEST(ChmTracker, FollowsRollWithinBounds) {
  auto t = chm();
  const CaseRun r = run(*t, scripted("roll", 40));
  EXPECT_EQ(r.stats.lostFrames, 0);
  EXPECT_LT(r.stats.meanRoll, 1.0);
  EXPECT_LT(r.stats.maxRotation, 2.5);
  EXPECT_LT(r.stats.meanTranslation, 4.0);
}

TEST(ChmTracker, FollowsYawWithinBoundsAndBeatsTheFeatureBaseline) {
  const SyntheticCase c = scripted("yaw", 40);
  auto t = chm();
  const CaseRun r = run(*t, c);
  EXPECT_EQ(r.stats.lostFrames, 0);
  EXPECT_LT(r.stats.meanYaw, 4.0);
  EXPECT_LT(r.stats.meanRotation, 6.0);
  EXPECT_LT(r.stats.maxRotation, 11.0);
  EXPECT_LT(r.stats.finalRotation, 2.0) << "re-registration to the key frame near frontal";
  auto f = features();
  const CaseRun b = run(*f, c);
  EXPECT_LT(r.stats.meanRotation, b.stats.meanRotation) << "the paper's Fig. 8: CHM steadier at large rotation";
}

TEST(ChmTracker, ExactModelIsTrackedClosely) {
  // On a textured cylinder the model is exact: what remains is the tracker's own error.
  const Fixture& f = fixture();
  const ProjectedFace cyl = makeProjectedCylinder(f.face.texture, 67.5, 80, 80);
  const SyntheticCase c = makeSyntheticCase("yaw", cyl, f.cam, 40);
  ChmOptions o;
  o.faceWidthMm = 135;
  o.boxWidthShare = 1;  // the box is exactly the cylinder's silhouette
  CylinderHeadTracker t(f.cam, o);
  const CaseRun r = runSyntheticCase(t, c, cyl, f.cam, f.background);
  EXPECT_EQ(r.stats.lostFrames, 0);
  EXPECT_LT(r.stats.meanRotation, 1.5);
  EXPECT_LT(r.stats.meanTranslation, 6.0);
}

TEST(ChmTracker, SuddenOccluderRollsBackTheTemplateAndIsRecoveredFrom) {
  SyntheticCase c = scripted("occluder", 40);
  // Replace the sweeping hand by one that appears at once over 30 % of the face box for 8
  // frames: the frame-level occlusion test must fire and restore the last good template.
  const cv::Rect fb = faceBoxAt(fixture().face, c.truth[0], fixture().cam);
  std::fill(c.occluder.begin(), c.occluder.end(), cv::Rect());
  for (int k = 14; k < 22; ++k) c.occluder[k] = cv::Rect(fb.x + fb.width / 2, fb.y + fb.height / 5, fb.width / 2, fb.height * 6 / 10);
  auto t = chm();
  auto* tracker = static_cast<CylinderHeadTracker*>(t.get());
  const CaseRun r = run(*t, c);
  EXPECT_EQ(r.stats.lostFrames, 0);
  EXPECT_GE(r.occludedFrames, 4);
  EXPECT_GE(tracker->rollbacks(), 4);
  // The box covers half the face box's width, which is more than half of the template
  // since the cylinder spans only the silhouette share of the box: measured ≤ 7.0° during
  // the occlusion (was ≤ 5° with the cylinder as wide as the box), 1.5–2° before it.
  for (int k = 14; k < 22; ++k) EXPECT_LT(r.rotationError[k], 8.5) << "frame " << k;
  ASSERT_GE(r.framesToRecover, 0);
  EXPECT_LE(r.framesToRecover, 5);
}

TEST(ChmTracker, LightingChangeStaysWithinBounds) {
  auto t = chm();
  const CaseRun r = run(*t, scripted("lighting", 40));
  EXPECT_EQ(r.stats.lostFrames, 0);
  EXPECT_LT(r.stats.meanRotation, 5.0);
}

// Frames 0–11 normal, 12–16 without the face, then the face again (moved): the tracker must
// say lost while it is gone and recovered when it is back, with an accurate pose.
SyntheticCase vanishingFace(int frames, const Eigen::Vector3d& shiftAfter) {
  SyntheticCase c = scripted("occluder", frames);  // gentle yaw (±10°), occluder removed
  std::fill(c.occluder.begin(), c.occluder.end(), cv::Rect());
  for (int k = 17; k < frames; ++k) c.truth[k] = HeadPose::fromEuler(c.truth[k].euler(), c.truth[k].translation + shiftAfter);
  return c;
}

void runVanishing(HeadTracker& t, const SyntheticCase& c, std::vector<TrackResult>& out) {
  const Fixture& f = fixture();
  for (int k = 0; k < int(c.truth.size()); ++k) {
    const cv::Mat frame = (k >= 12 && k < 17) ? f.background.clone() : renderSyntheticFrame(c, k, f.face, f.cam, f.background);
    out.push_back(k == 0 ? t.initialise(frame, faceBoxAt(f.face, c.truth[0], f.cam)) : t.track(frame));
  }
}

TEST(ChmTracker, SaysLostWhenTheFaceLeavesAndRecoversWhenItReturns) {
  const SyntheticCase c = vanishingFace(24, Eigen::Vector3d::Zero());
  auto t = chm();
  std::vector<TrackResult> res;
  runVanishing(*t, c, res);
  for (int k = 1; k < 12; ++k) EXPECT_NE(res[k].status, TrackStatus::Lost) << k;
  for (int k = 13; k < 17; ++k) EXPECT_EQ(res[k].status, TrackStatus::Lost) << k;
  int recoveredAt = -1;
  for (int k = 17; k < 24 && recoveredAt < 0; ++k)
    if (res[k].status == TrackStatus::Recovered) recoveredAt = k;
  ASSERT_GE(recoveredAt, 17);
  EXPECT_LE(recoveredAt, 19);
  HeadPose rel;
  rel.rotation = res.back().pose.rotation * res[0].pose.rotation.conjugate();
  HeadPose truth;
  truth.rotation = c.truth.back().rotation;
  EXPECT_LT(rotationErrorDeg(rel, truth), 3.0);
}

TEST(ChmTracker, AskTheRedetectorWhenLostAndUseItsBox) {
  // The face comes back 50 mm to the right, beyond the lost tracker's search window.
  const SyntheticCase c = vanishingFace(24, Eigen::Vector3d(50, 0, 0));
  auto t = chm();
  int calls = 0;
  const Fixture& f = fixture();
  t->setRedetector([&](const cv::Mat& frame) -> std::optional<cv::Rect> {
    ++calls;
    // A stand-in detector: the true box when the face is in the frame, nothing otherwise.
    if (cv::norm(frame, f.background, cv::NORM_L1) < 1) return std::nullopt;
    for (int k = 17; k < 24; ++k)
      return faceBoxAt(f.face, c.truth[k], f.cam);
    return std::nullopt;
  });
  std::vector<TrackResult> res;
  runVanishing(*t, c, res);
  EXPECT_GE(calls, 4);
  int recoveredAt = -1;
  for (int k = 17; k < 24 && recoveredAt < 0; ++k)
    if (res[k].status == TrackStatus::Recovered) recoveredAt = k;
  ASSERT_GE(recoveredAt, 17);
  EXPECT_LE(recoveredAt, 19);
}

TEST(FeatureTracker, FollowsRollAndSaysLostWithoutTheFace) {
  auto f = features();
  const CaseRun r = run(*f, scripted("roll", 30));
  EXPECT_EQ(r.stats.lostFrames, 0);
  EXPECT_LT(r.stats.meanRotation, 10.0);
  auto g = features();
  std::vector<TrackResult> res;
  runVanishing(*g, vanishingFace(20, Eigen::Vector3d::Zero()), res);
  EXPECT_EQ(res[14].status, TrackStatus::Lost);
}

}  // namespace
}  // namespace fc
