// Issue 16 on faces the project was not tuned on: the population's TEST faces (split = test
// in tests/data/population/population.csv), rendered by core's software renderer (no display
// needed), tracked as `facecloner track` tracks. Parameters were chosen on the training faces;
// these tests only measure.
#include "core/clone/rendered_pose_evaluation.h"
#include "core/detect/cnn_landmarks.h"
#include "core/detect/face_detector.h"
#include "core/mesh/load_avatar_mesh.h"
#include "core/synth/face_population.h"
#include "core/synth/population_scene.h"
#include "core/synth/raster_synthetic_renderer.h"
#include "core/track/face_relief.h"
#include "core/track/landmark_pose.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

namespace fc {
namespace {

std::vector<PopulationFace> split(const std::string& which) {
  const auto dir = defaultPopulationDir();
  if (dir.empty()) return {};
  return populationSplit(readPopulation(dir), which);
}

PopulationFace testFace(const std::string& id) {
  for (const auto& f : split("test"))
    if (f.id == id) return f;
  ADD_FAILURE() << id << " is not a test face";
  return {};
}

constexpr const char* kOccluderFace = "voc001322_man_left";
constexpr const char* kYaw60Face = "voc004587_man";
// Measured 4.3° (max 7.2°) on this face at 320×240.
constexpr double kYaw60MeanBoundDeg = 8;

TEST(PopulationPose, TheLandmarkPoseModelIsTheMeanOfTheTrainingFacesOnly) {
  const auto train = split("train");
  ASSERT_FALSE(train.empty());
  std::vector<Positions> shapes;
  for (const auto& f : train) shapes.push_back(loadAvatarMesh(f.mesh).positions());
  const LandmarkPoseModel built = buildLandmarkPoseModel(shapes);
  const LandmarkPoseModel& shipped = defaultLandmarkPoseModel();
  ASSERT_FALSE(shipped.empty()) << "resources/detect/landmark_pose_model.yml is missing";
  EXPECT_EQ(shipped.faces, int(train.size()));
  ASSERT_EQ(shipped.ibug, built.ibug);
  for (size_t i = 0; i < built.head.size(); ++i) EXPECT_LT((shipped.head[i] - built.head[i]).norm(), 1e-6) << i;
  // The nose tip (iBUG 31) is in front of the outer eye corners (iBUG 37/46): head z is away from the camera.
  const auto at = [&](int ibug) { return shipped.head[size_t(std::find(shipped.ibug.begin(), shipped.ibug.end(), ibug) - shipped.ibug.begin())]; };
  EXPECT_LT(at(31).z() + 25, at(37).z());
  EXPECT_LT(at(31).z() + 25, at(46).z());
}

TEST(PopulationPose, TheFaceReliefIsTheMeanOfTheTrainingFacesOnly) {
  const auto train = split("train");
  ASSERT_FALSE(train.empty());
  std::vector<AvatarMesh> meshes;
  for (const auto& f : train) meshes.push_back(loadAvatarMesh(f.mesh));
  const MeanFace built = buildMeanFace(meshes);
  const auto shipped = defaultFaceRelief();
  ASSERT_TRUE(shipped && shipped->face) << "resources/track/face_relief.yml is missing";
  EXPECT_EQ(shipped->face->faces, int(train.size()));
  ASSERT_EQ(shipped->face->vertices.size(), built.vertices.size());
  ASSERT_EQ(shipped->face->triangles, built.triangles);
  double worst = 0;
  for (size_t i = 0; i < built.vertices.size(); ++i)
    worst = std::max(worst, (shipped->face->vertices[i] - built.vertices[i]).norm());
  EXPECT_LT(worst, 1e-9);
}

TEST(PopulationPose, TheLandmarkPoseReadsATestFacesTurnFromItsOwnPoints) {
  const AvatarMesh mesh = loadAvatarMesh(testFace("hopper").mesh);
  RasterSyntheticRenderer renderer(mesh);
  SceneOptions scene;
  const auto detector = makeFaceDetector();
  const HeadPose front = renderer.head().frontalPose(scene.camera);
  std::optional<HeadPose> first;
  for (const EulerDeg e : {EulerDeg{0, 0, 0}, EulerDeg{20, 0, 0}, EulerDeg{-35, 0, 0}, EulerDeg{0, 15, 0},
                           EulerDeg{25, -10, 10}}) {
    HeadPose truth = front;
    truth.rotation = HeadPose::fromEuler(e).rotation;
    const cv::Mat image = renderer.render(nullptr, truth, scene);
    const auto faces = detector->detect(image);
    ASSERT_FALSE(faces.empty());
    const auto lm = cnnLandmarks(image, faces[0]);
    ASSERT_TRUE(lm);
    const auto pose = landmarkPose(defaultLandmarkPoseModel(), lm->ibug, scene.camera);
    ASSERT_TRUE(pose);
    if (!first) first = pose;
    HeadPose rel;
    rel.rotation = pose->rotation * first->rotation.conjugate();
    const double err = rotationErrorDeg(rel, HeadPose::fromEuler(e));
    std::cout << "landmark pose on hopper at yaw " << e.yaw << " pitch " << e.pitch << " roll " << e.roll << ": error "
              << err << "°\n";
    // The landmark pose reads turns a little short, more the larger they are (training faces:
    // 1.5° mean under 10°, 5–8° at 20–30°); the check's margin grows with the turn for that.
    // Measured on this test face: 4.8° at yaw 20, 8.4° at yaw −35, 6.2° at pitch 15, 7.9° combined.
    const double turn = rotationErrorDeg(HeadPose::fromEuler(e), HeadPose{});
    EXPECT_LT(err, 2.0 + 0.4 * turn)
        << "yaw " << e.yaw << " pitch " << e.pitch << " roll " << e.roll;
  }
}

// One scripted case on a test face at 320×240 through the software renderer, as
// `facecloner evaluate-pose` runs it.
PoseRunResult runCase(const std::string& face, const std::string& motion, int frames, bool check = true,
                      bool relief = true) {
  const AvatarMesh mesh = loadAvatarMesh(testFace(face).mesh);
  RasterSyntheticRenderer renderer(mesh);
  SceneOptions scene;
  scene.camera = PinholeCamera::forImage(320, 240);
  const ScriptedScene scripted(renderer, MotionScript::builtin(motion).resampled(frames), scene, 3);
  PoseRunOptions o;
  o.sensorNoiseGrey = 2;
  o.landmarkCheck = check;
  o.faceRelief = relief;
  const PoseRunResult r = runRenderedPoseCase(scripted, o);
  std::cout << face << " " << motion << (check ? "" : " (no check)") << (relief ? "" : " (bare cylinder)") << ": mean " << r.stats.meanRotation << "°, max "
            << r.stats.maxRotation << "°, lost " << r.stats.lostFrames << ", tracked > 10°: " << r.silentFailures
            << ", lost while ≥ 70 % hidden " << r.heavyOccludedLost << "/" << r.heavyOccludedFrames << ", to recover "
            << r.framesToRecover << "\n";
  return r;
}

TEST(PopulationPose, UnderAHandThatHidesMostOfATestFaceTheTrackerSaysLostThenComesBack) {
  const PoseRunResult r = runCase(kOccluderFace, "occluder70", 70);
  ASSERT_GT(r.heavyOccludedFrames, 5);
  EXPECT_EQ(r.silentFailures, 0) << "no frame may be reported tracked more than 10° off";
  EXPECT_GE(r.heavyOccludedLost, r.heavyOccludedFrames * 8 / 10);
  EXPECT_GE(r.framesToRecover, 0);
  EXPECT_LE(r.framesToRecover, 5);
  // The cylinder tracker alone keeps reporting `tracked` under the hand.
  const PoseRunResult alone = runCase(kOccluderFace, "occluder70", 70, false);
  EXPECT_LT(alone.heavyOccludedLost, alone.heavyOccludedFrames / 2);
}

TEST(PopulationPose, AtSixtyDegreesOfYawATestFaceIsNeverReportedTrackedWhileWrong) {
  const PoseRunResult r = runCase(kYaw60Face, "yaw60", 90);
  EXPECT_EQ(r.silentFailures, 0);
  EXPECT_LT(r.stats.meanRotation, kYaw60MeanBoundDeg);
}

TEST(PopulationPose, TheFaceReliefReadsATestFacesTurnsBetterThanTheBareCylinder) {
  // Measured at 320×240: hopper yaw 1.3° (bare cylinder 2.0°). Bound: the goal's 1.5° plus
  // the small image's margin.
  const PoseRunResult relief = runCase("voc002470_front", "yaw", 60);
  const PoseRunResult bare = runCase("voc002470_front", "yaw", 60, true, false);
  EXPECT_LT(relief.stats.meanRotation, bare.stats.meanRotation);
  EXPECT_LT(relief.stats.meanRotation, 2.0);
  EXPECT_EQ(relief.silentFailures, 0);
}

// A hand sliding in slowly on the scene the key frame's rules were chosen on: training face
// bald_a_2 under occluder70 as `facecloner evaluate-pose --split train --faces bald_a_2
// --renderers raster --sizes 640x480 --motions occluder70` renders it (7th training face: light
// elevation 35°, azimuth −25°, seed 1 + 7·6). The dynamic template keeps matching 0.89–1.0 and
// adopts the hand; without a key frame's say the pose follows the hand 13° away and 19 frames
// are reported tracked so (measured). The default rule (ChmOptions::unrecognisedBelow: the key
// frame no longer recognises the face, and the pose has turned from the last confirmed one)
// loses it instead; so does the key frame's doubt (keyFrameDoubtBelow, off by default), which
// holds the template as well.
TEST(PopulationPose, ASlidingHandIsNotFollowedOnceTheKeyFrameNoLongerRecognisesTheFace) {
  const std::vector<PopulationFace> train = split("train");
  const auto at = std::find_if(train.begin(), train.end(), [](const PopulationFace& f) { return f.id == "bald_a_2"; });
  ASSERT_NE(at, train.end());
  const size_t si = size_t(at - train.begin());
  ASSERT_EQ(si, 6u) << "the scene below is the 7th training face's";
  const AvatarMesh mesh = loadAvatarMesh(at->mesh);
  RasterSyntheticRenderer renderer(mesh);
  const PopulationScene room =
      populationScene(MotionScript::builtin("occluder70"), si, 0, PinholeCamera::forImage(640, 480));
  ASSERT_EQ(room.scene.lightElevationDeg, 35);
  const ScriptedScene scripted(renderer, room.script, room.scene, room.seed);
  PoseRunOptions o;
  o.sensorNoiseGrey = 2;
  const PoseRunResult defaults = runRenderedPoseCase(scripted, o);
  o.unrecognisedBelow = 0;
  o.keyFrameDoubtBelow = 0.8;
  const PoseRunResult doubt = runRenderedPoseCase(scripted, o);
  o.keyFrameDoubtBelow = 0;
  const PoseRunResult trusting = runRenderedPoseCase(scripted, o);
  std::cout << "bald_a_2 occluder70: tracked > 10° with the defaults " << defaults.silentFailures << ", with the doubt "
            << doubt.silentFailures << ", trusting the template " << trusting.silentFailures
            << "; lost while ≥ 70 % hidden " << defaults.heavyOccludedLost << "/" << defaults.heavyOccludedFrames
            << " (trusting " << trusting.heavyOccludedLost << ")\n";
  EXPECT_GE(trusting.silentFailures, 10) << "the scene no longer shows the template following the hand";
  for (const PoseRunResult* r : {&defaults, &doubt}) {
    EXPECT_EQ(r->silentFailures, 0);
    EXPECT_EQ(r->heavyOccludedLost, r->heavyOccludedFrames);
    EXPECT_GE(r->framesToRecover, 0);
    EXPECT_LE(r->framesToRecover, 5);
  }
}

}  // namespace
}  // namespace fc
