// The analysis stage on drawn ground truth (OpenCV-only renderer, true poses): a known
// expression is recovered in IODs, a pure head turn is not read as expression, the neutral
// calibration and the lost-face easing behave as documented.
#include "tests/clone/drawn_face_fixture.h"

#include "core/clone/face_shape_prior.h"

#include <gtest/gtest.h>

namespace fc {
namespace {

using test::DrawnFace;

constexpr int kMouthR = 8, kLowerLip = 11, kBrowInnerR = 1;

SourceFrame frameOf(int i, cv::Mat image, const std::optional<HeadPose>& pose) {
  SourceFrame f;
  f.index = i;
  f.image = std::move(image);
  f.timeSec = i / 30.0;
  f.truePose = pose;
  return f;
}

FaceAnalyser analyserFor(const DrawnFace& fx) {
  return FaceAnalyser({}, fx.initialiser(), fx.truthPoseOptions(),
                      std::make_shared<FaceShapePrior>(defaultFaceShapePrior()));
}

TEST(FaceAnalyser, SearchesWhileNoFaceIsFound) {
  DrawnFace fx;
  FaceAnalyser a({}, [](const cv::Mat&) { return std::optional<FaceInit>(); }, fx.truthPoseOptions());
  const Analysis r = a.analyse(frameOf(0, fx.background, fx.start), false, {});
  EXPECT_EQ(r.status, CloneStatus::Searching);
  EXPECT_EQ(r.dv.norm(), 0.0);
}

TEST(FaceAnalyser, CalibratesThenRecoversAKnownExpressionWithinThreePercentOfIod) {
  DrawnFace fx;
  FaceAnalyser a = analyserFor(fx);
  const AnalyserOptions o = fx.truthPoseOptions();
  int i = 0;
  for (; i < o.calibrationFrames; ++i) {
    const Analysis r = a.analyse(frameOf(i, fx.draw(fx.restFace, fx.start), fx.start), false, {});
    EXPECT_EQ(r.status, CloneStatus::Calibrating) << i;
  }
  // Open the mouth and smile over 8 frames, hold 4.
  const FeatureTable full = knownExpression("mouth_open", fx.rig, fx.rest) + knownExpression("smile", fx.rig, fx.rest);
  double worst = 0, worstLowerLip = 0;
  int worstFeature = -1, worstFrame = -1;
  for (int k = 1; k <= 12; ++k, ++i) {
    const ProjectedFace f = fx.faceWith(full * std::min(1.0, k / 8.0));
    const Analysis r = a.analyse(frameOf(i, fx.draw(f, fx.start), fx.start), false, {});
    ASSERT_EQ(r.status, CloneStatus::Tracking);
    for (int feature : {kMouthR, kBrowInnerR}) {
      const double e = (r.dv.row(feature).head<2>().transpose() - fx.truthDv(feature, f)).norm();
      if (e > worst) std::tie(worst, worstFeature, worstFrame) = std::make_tuple(e, feature, k);
    }
    worstLowerLip = std::max(worstLowerLip, (r.dv.row(kLowerLip).head<2>().transpose() - fx.truthDv(kLowerLip, f)).norm());
    if (k == 12) {
      EXPECT_GT(r.dv(kLowerLip, 1), 0.1) << "the lower lip came down (head y is down)";
      EXPECT_LT(r.dv(kMouthR, 0), -0.02) << "the right mouth corner moved to the subject's right (image left)";
    }
  }
  EXPECT_LT(100 * worst, 3.0) << "worst error over the ramp, % IOD (feature " << worstFeature << ", ramp frame "
                               << worstFrame << ")";
  // The lower lip's outer border is a soft edge; on the high-pass image LK leans on the
  // mouth opening's sharp inner edge instead, which moves further (measured 4.9 % IOD at the
  // full opening on this drawn face, 1.4 % on the raw image). The high-pass image is kept
  // because on the VTK-rendered, lit face it lowers this point's error under head motion from
  // 2.5 % to 0.85 % and the yaw ±30° cross-talk of all points from 1.9 % to 0.5 % (docs/cloning.md).
  EXPECT_LT(100 * worstLowerLip, 6.0) << "worst lower-lip error over the ramp, % IOD";
}

TEST(FaceAnalyser, PureHeadTurnIsNotReadAsExpression) {
  DrawnFace fx;
  FaceAnalyser a = analyserFor(fx);
  double sum = 0;
  int n = 0;
  for (int i = 0; i < 40; ++i) {
    const double yaw = i < 10 ? 0 : 25.0 * (i - 10) / 30.0;  // 0 → 25°
    const HeadPose pose = HeadPose::fromEuler({yaw, 0.3 * yaw, 0}, fx.start.translation);
    const Analysis r = a.analyse(frameOf(i, fx.draw(fx.restFace, pose), pose), false, {});
    if (r.status != CloneStatus::Tracking) continue;
    for (const auto& c : fx.rig.correspondences) {
      sum += r.dv.row(c.feature).head<2>().norm();
      ++n;
    }
  }
  ASSERT_GT(n, 0);
  EXPECT_LT(100 * sum / n, 2.0) << "mean |δv| during the turn, % IOD";
}

TEST(FaceAnalyser, LostFaceEasesBackToNeutral) {
  DrawnFace fx;
  FaceAnalyser a = analyserFor(fx);
  int i = 0;
  for (; i < 10; ++i) a.analyse(frameOf(i, fx.draw(fx.restFace, fx.start), fx.start), false, {});
  const FeatureTable open = knownExpression("mouth_open", fx.rig, fx.rest);
  Analysis r;
  for (int k = 1; k <= 8; ++k, ++i)  // the mouth opens over 6 frames (0.2 s)
    r = a.analyse(frameOf(i, fx.draw(fx.faceWith(open * std::min(1.0, k / 6.0)), fx.start), fx.start), false, {});
  const double before = r.dv.norm();
  ASSERT_GT(before, 0.1);
  double last = before;
  for (int k = 0; k < 30; ++k, ++i) {
    r = a.analyse(frameOf(i, fx.background, std::nullopt), false, {});  // no pose: lost
    EXPECT_EQ(r.status, CloneStatus::Lost);
    EXPECT_LT(r.dv.norm(), last);
    last = r.dv.norm();
  }
  EXPECT_LT(last, 0.1 * before) << "one second after the loss the avatar is close to neutral";
}

// While the face is lost the head tracker searches for it every frame: with a redetector set,
// that is the box-only search, not the initialiser (whose landmark network is the expensive
// half of a detection), and the initialiser ran once, at the start.
TEST(FaceAnalyser, ALostFaceIsSearchedByTheRedetectorNotTheInitialiser) {
  DrawnFace fx;
  int inits = 0, searches = 0;
  const FaceInitialiser init = fx.initialiser();
  AnalyserOptions o;
  o.redetector = [&](const cv::Mat&) -> std::optional<cv::Rect> {
    ++searches;
    return std::nullopt;
  };
  FaceAnalyser a(namedTracker("chm"), [&](const cv::Mat& m) { return ++inits, init(m); }, o);
  int i = 0, lost = 0;
  for (; i < 10; ++i) a.analyse(frameOf(i, fx.draw(fx.restFace, fx.start), std::nullopt), false, {});
  for (int k = 0; k < 10; ++k, ++i)
    lost += a.analyse(frameOf(i, fx.background, std::nullopt), false, {}).status == CloneStatus::Lost;
  EXPECT_GT(lost, 0) << "an empty background loses the face";
  EXPECT_GT(searches, 0) << "the lost face was searched for";
  EXPECT_EQ(inits, 1) << "only the start ran the initialiser";
}

TEST(NeutralCalibration, RemovesTheRestFaceOffset) {
  NeutralCalibration c(4);
  FeatureTable raw = zeroFeatureTable();
  raw(3, 1) = 0.02;  // a rest face that is not the first frame's exactly
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(c.apply(raw)(3, 1), 0.0, 1e-12);
  EXPECT_FALSE(c.calibrating());
  raw(3, 1) = 0.12;
  EXPECT_NEAR(c.apply(raw)(3, 1), 0.10, 1e-12);
  c.restart();
  EXPECT_TRUE(c.calibrating());
}

}  // namespace
}  // namespace fc
