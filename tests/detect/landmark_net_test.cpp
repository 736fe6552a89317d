// The 68-point landmark network (core/detect/landmark_net.h, cnn_landmarks.h): its weight
// file, the layer layout (checked by where its points land on real faces: a transposed
// filter or a shifted padding gives points far off), the mirrored second opinion, and the
// fallback to the geometric stages when the model file is missing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include <unistd.h>

#include <opencv2/imgproc.hpp>

#include "core/detect/blazeface_decoding.h"
#include "core/detect/blazeface_detector.h"
#include "core/detect/cnn_landmarks.h"
#include "core/detect/cnn_point_offsets.h"
#include "core/detect/dlib_landmarks_xml.h"
#include "core/detect/face_model_training.h"
#include "core/detect/landmark_evaluation.h"
#include "core/detect/landmark_net.h"
#include "core/detect/tfjs_weights.h"
#include "tests/detect/detect_test_data.h"

namespace fc {
namespace {

namespace fs = std::filesystem;

fs::path manifest() { return detectResourceDir() / "face_landmark_68_model-weights_manifest.json"; }

const LabelledFacePhoto& astronaut() {
  static const LabelledFacePhoto a = astronautTrainingPhoto();
  return a;
}

double meanMajorError(const std::vector<cv::Point2f>& pts, const std::vector<cv::Point2f>& truth) {
  double s = 0;
  for (int k = 0; k < kMajorFeatureCount; ++k) s += cv::norm(pts[k] - truth[k]);
  return s / kMajorFeatureCount / interOcularDistance(truth);
}

TEST(TfjsWeights, ReadsTheShippedLandmarkModel) {
  const auto w = readTfjsWeights(manifest());
  // 4 dense blocks × (conv0 + 3 separable) and the fully connected layer.
  ASSERT_TRUE(w.count("fc/weights"));
  EXPECT_EQ(w.at("fc/weights").shape, (std::vector<int>{256, 136}));
  EXPECT_EQ(w.at("dense0/conv0/filters").shape, (std::vector<int>{3, 3, 3, 32}));
  EXPECT_EQ(w.at("dense3/conv3/depthwise_filter").shape, (std::vector<int>{3, 3, 256, 1}));
  size_t values = 0;
  for (const auto& [name, t] : w) {
    values += t.size();
    for (float v : t.values) ASSERT_TRUE(std::isfinite(v)) << name;
  }
  // uint8-quantised: one byte per value, so the values add up to the shard's size.
  EXPECT_EQ(values, size_t(fs::file_size(detectResourceDir() / "face_landmark_68_model.bin")));
  // Dequantised filters are small, centred numbers, not raw bytes 0..255.
  const auto& f = w.at("dense1/conv1/pointwise_filter").values;
  const auto [lo, hi] = std::minmax_element(f.begin(), f.end());
  EXPECT_LT(*lo, 0.f);
  EXPECT_GT(*hi, 0.f);
  EXPECT_LT(*hi - *lo, 4.f);
}

TEST(TfjsWeights, RejectsMissingAndTruncatedFiles) {
  EXPECT_THROW(readTfjsWeights("/nonexistent/manifest.json"), DetectError);
  const fs::path dir = fs::temp_directory_path() / ("fc_tfjs_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  fs::copy_file(manifest(), dir / manifest().filename(), fs::copy_options::overwrite_existing);
  {
    std::ifstream in(detectResourceDir() / "face_landmark_68_model.bin", std::ios::binary);
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    bytes.resize(bytes.size() - 100);
    std::ofstream(dir / "face_landmark_68_model.bin", std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
  }
  EXPECT_THROW(readTfjsWeights(dir / manifest().filename()), DetectError);
  EXPECT_THROW(LandmarkNet68{dir / manifest().filename()}, DetectError);
  fs::remove_all(dir);
}

TEST(LandmarkNet, MirrorIndexPairsLeftAndRight) {
  const auto& m = ibug68MirrorIndex();
  ASSERT_EQ(m.size(), 68u);
  int selfMapped = 0;
  for (int i = 0; i < 68; ++i) {
    EXPECT_EQ(m[m[i]], i) << i;  // an involution
    selfMapped += m[i] == i;
  }
  // Midline points: jaw tip, nose bridge (4), nose tip, 2 outer-lip and 2 inner-lip centres, upper/lower.
  EXPECT_EQ(selfMapped, 1 + 4 + 1 + 2 + 2);
  EXPECT_EQ(m[36], 45);  // outer eye corners
  EXPECT_EQ(m[48], 54);  // mouth corners
}

TEST(LandmarkNet, PlacesTheAstronautPointsAndAgreesWithItsMirror) {
  const auto& a = astronaut();
  LandmarkNet68 net;
  const cv::Rect2f crop = landmarkCropFromBox(a.faceBox);
  const auto plain = net.run(a.bgr, crop), mirrored = net.runMirrored(a.bgr, crop);
  ASSERT_EQ(plain.size(), 68u);
  const double e = meanMajorError(featurePointsFromIbug68(plain), a.feature);
  double dis = 0;
  for (int i = 0; i < 68; ++i) dis += cv::norm(plain[i] - mirrored[i]);
  dis /= 68 * interOcularDistance(a.feature);
  std::cout << "astronaut, landmark network: 12-point error / IOD " << e << ", plain vs mirrored " << dis << "\n";
  // The astronaut's points follow the avatar mesh's convention, not iBUG's (see
  // feature_point_init_test), so the bound is loose; a wrong filter layout puts the points
  // a face width off, a wrong padding several pixels.
  EXPECT_LT(e, 0.08);
  EXPECT_LT(dis, 0.05);
}

// The faster layouts (pad_mode SAME, running sums) are the first layout's arithmetic: a
// padding on the wrong side moves points by input pixels (~1 % of the eye distance and up),
// float re-association by far less.
TEST(LandmarkNet, EveryLayoutGivesTheSamePoints) {
  const auto& a = astronaut();
  const cv::Rect2f crop = landmarkCropFromBox(a.faceBox);
  LandmarkNetLayout first;
  first.samePadMode = first.runningSums = first.padSmallDepthwise = false;
  const auto reference = LandmarkNet68({}, first).run(a.bgr, crop);
  for (const bool same : {false, true})
    for (const bool running : {false, true})
      for (const bool padded : {false, true}) {
        LandmarkNetLayout layout;
        layout.samePadMode = same, layout.runningSums = running, layout.padSmallDepthwise = padded;
        const auto pts = LandmarkNet68({}, layout).run(a.bgr, crop);
        double worst = 0;
        for (int i = 0; i < 68; ++i) worst = std::max(worst, cv::norm(pts[i] - reference[i]));
        EXPECT_LT(worst / interOcularDistance(a.feature), 1e-3)
            << "pad_mode SAME " << same << ", running sums " << running << ", padded small depthwise " << padded;
      }
}

// The astronaut photo turned by `degrees` about its face centre, BlazeFace's face in it and
// the network's 68 points; the same rotation maps upright image points into it.
struct TurnedFace {
  cv::Matx23d rotation;
  std::vector<cv::Point2f> ibug;
  double mirrorDisagreement = 0;  // mean over the 68 points, per eye distance
};

TurnedFace networkOnTurnedAstronaut(double degrees, bool levelEyes) {
  const auto& a = astronaut();
  const cv::Point2f centre(a.faceBox.x + a.faceBox.width / 2, a.faceBox.y + a.faceBox.height / 2);
  TurnedFace t;
  t.rotation = cv::Matx23d(cv::getRotationMatrix2D(centre, degrees, 1.0));
  cv::Mat turned;
  cv::warpAffine(a.bgr, turned, t.rotation, a.bgr.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  BlazeFaceDetector det;
  det.refineKeypoints = false;  // as facecloner detect runs it with the network
  const auto faces = det.detect(turned);
  if (faces.empty()) return t;
  CnnLandmarkOptions o;
  o.levelEyes = levelEyes;
  if (const auto lm = cnnLandmarks(turned, faces.front(), o)) {
    t.ibug = lm->ibug;
    for (float d : lm->disagreement) t.mirrorDisagreement += d / lm->disagreement.size();
  }
  return t;
}

// Mean distance over the 68 points between the turned photo's points and the upright
// photo's points carried through the same rotation, per eye distance.
double turnedDisagreement(const TurnedFace& t, const std::vector<cv::Point2f>& upright) {
  double s = 0;
  for (size_t i = 0; i < upright.size(); ++i) {
    const cv::Point2f& p = upright[i];
    const cv::Point2d expected(t.rotation(0, 0) * p.x + t.rotation(0, 1) * p.y + t.rotation(0, 2),
                               t.rotation(1, 0) * p.x + t.rotation(1, 1) * p.y + t.rotation(1, 2));
    s += cv::norm(cv::Point2d(t.ibug[i]) - expected);
  }
  return s / upright.size() / interOcularDistance(astronaut().feature);
}

TEST(LandmarkNet, LevellingTheEyesFollowsATurnedFace) {
  const TurnedFace upright = networkOnTurnedAstronaut(0, true);
  ASSERT_EQ(upright.ibug.size(), 68u);
  for (const double degrees : {-25.0, 25.0}) {
    const TurnedFace level = networkOnTurnedAstronaut(degrees, true), plain = networkOnTurnedAstronaut(degrees, false);
    ASSERT_EQ(level.ibug.size(), 68u) << degrees;
    ASSERT_EQ(plain.ibug.size(), 68u) << degrees;
    const double eLevel = turnedDisagreement(level, upright.ibug), ePlain = turnedDisagreement(plain, upright.ibug);
    std::cout << "astronaut turned " << degrees << " deg: 68 points against the upright ones / IOD, eyes levelled "
              << eLevel << ", not levelled " << ePlain << "; plain vs mirrored " << level.mirrorDisagreement << " / "
              << plain.mirrorDisagreement << "\n";
    // Measured 1.1 % levelled against 1.6–1.7 % not, at ±25°: the points follow the turned
    // face (a wrong inverse mapping or a turn the wrong way puts them a face width off).
    EXPECT_LT(eLevel, 0.015) << degrees;
    EXPECT_LT(eLevel, ePlain) << degrees;
    // The mirrored crop is the levelled crop's mirror: the two still agree as upright (< 5 %).
    EXPECT_LT(level.mirrorDisagreement, 0.05) << degrees;
  }
}

TEST(LandmarkNet, EyeLineRollComesFromTheKeypointsOnly) {
  FaceCandidate face;
  face.box = cv::Rect2f(100, 100, 100, 100);
  EXPECT_EQ(eyeLineRoll(face), 0.0);  // cascade / skin-PCA: no keypoints, no turn
  face.keypoints.assign(kBfKeypointCount, cv::Point2f(150, 150));
  face.keypoints[kBfRightEye] = {130, 130};  // the subject's right eye, on the image's left
  face.keypoints[kBfLeftEye] = {170, 140};   // lower: the head leans to its left shoulder
  EXPECT_NEAR(eyeLineRoll(face), std::atan2(10.0, 40.0), 1e-6);
  // Without keypoints the crop is the axis-aligned one whatever levelEyes says.
  const auto& a = astronaut();
  FaceCandidate plain;
  plain.box = a.faceBox;
  CnnLandmarkOptions off;
  off.levelEyes = false;
  const auto on = cnnLandmarks(a.bgr, plain), without = cnnLandmarks(a.bgr, plain, off);
  ASSERT_TRUE(on && without);
  for (int i = 0; i < 68; ++i) EXPECT_LT(cv::norm(on->ibug[i] - without->ibug[i]), 1e-3) << i;
}

TEST(LandmarkNet, LevellingTheEyesPaysOnDlibTrainingFaces) {
  // The choice of levelEyes (on by default) was made on these faces (docs/detection.md).
  const auto xml = test::dlibDir() / "training_with_face_landmarks.xml";
  FC_REQUIRE_FILE(xml);
  BlazeFaceDetector det;
  det.minFaceFraction = 0.06;
  det.refineKeypoints = false;  // as facecloner detect runs it with the network
  const auto images = readDlibLandmarksXml(xml);
  FeatureInitOptions level, plain;
  level.landmarks = plain.landmarks = LandmarkMethod::Cnn;
  plain.cnnLevelEyes = false;
  const auto el = evaluateLandmarks(images, det, level), ep = evaluateLandmarks(images, det, plain);
  std::cout << "dlib training faces, 12-point error / IOD: eyes levelled " << el.meanError() << " (frontal "
            << el.meanError(true) << ", worst " << el.worstError() << ", frontal " << el.worstError(true)
            << "), not levelled " << ep.meanError() << " (frontal " << ep.meanError(true) << ", worst "
            << ep.worstError() << ", frontal " << ep.worstError(true) << ")\n";
  EXPECT_LT(el.meanError(), ep.meanError());
  EXPECT_LE(el.meanError(true), ep.meanError(true));
  EXPECT_LT(el.worstError(), ep.worstError());
  EXPECT_LT(el.worstError(true), ep.worstError(true));
}

TEST(LandmarkNet, InitFeaturePointsUsesItByDefaultAndFollowsTheBox) {
  const auto& a = astronaut();
  const auto fp = initFeaturePoints(a.bgr, a.faceBox);
  EXPECT_TRUE(fp.landmarkNet);
  ASSERT_EQ(fp.points.size(), extendedFeaturePoints().size());
  ASSERT_EQ(fp.confidence.size(), fp.points.size());
  for (float c : fp.confidence) {
    EXPECT_GT(c, 0.f);
    EXPECT_LE(c, 1.f);
  }
  // Shifting the image and the box together shifts every point by the same amount.
  cv::Mat shifted = cv::Mat::zeros(a.bgr.rows + 40, a.bgr.cols + 60, a.bgr.type());
  a.bgr.copyTo(shifted(cv::Rect(60, 40, a.bgr.cols, a.bgr.rows)));
  const auto fs = initFeaturePoints(shifted, a.faceBox + cv::Point2f(60, 40));
  for (size_t i = 0; i < fp.points.size(); ++i) EXPECT_LT(cv::norm(fs.points[i] - fp.points[i] - cv::Point2f(60, 40)), 1.0);
  EXPECT_THROW(initFeaturePoints(cv::Mat(), a.faceBox), std::invalid_argument);
}

TEST(LandmarkNet, ALargeFaceGivesThePointsOfItsSmallerCopy) {
  // A face several times the 112-px input is area-reduced first, from the part of the image
  // the crop reaches only (not the whole frame, once per crop): the same face at 3× the size
  // must give the same points, scaled. Measured: within 0.8 % of the eye distance of the 1x
  // face's; 3.6 % against the annotation (1x: 3.5 %); an ROI origin 5 px off gives 5.9 %.
  const auto& a = astronaut();
  cv::Mat large;
  cv::resize(a.bgr, large, cv::Size(), 3, 3, cv::INTER_LINEAR);
  const cv::Rect2f box3(a.faceBox.x * 3, a.faceBox.y * 3, a.faceBox.width * 3, a.faceBox.height * 3);
  ASSERT_GT(box3.width, 2 * LandmarkNet68::kInput) << "the reduction path";
  const auto small = initFeaturePoints(a.bgr, a.faceBox), big = initFeaturePoints(large, box3);
  double worst = 0;
  std::vector<cv::Point2f> bigScaled;
  for (size_t i = 0; i < small.points.size(); ++i) {
    bigScaled.push_back(big.points[i] / 3.f);
    worst = std::max(worst, cv::norm(bigScaled[i] - small.points[i]));
  }
  const double iod = interOcularDistance(a.feature);
  const double errSmall = meanMajorError(small.points, a.feature), errBig = meanMajorError(bigScaled, a.feature);
  std::cout << "3x face: worst point " << worst / iod * 100 << " % IOD from the 1x face's; against the annotation "
            << errBig * 100 << " % (1x: " << errSmall * 100 << " %)\n";
  EXPECT_LT(worst / iod, 0.03);
  EXPECT_LT(errBig, errSmall + 0.01);
  // And a large face at the image's edge, half its crop outside: still a face's points.
  const cv::Mat edge = large(cv::Rect(int(box3.x + box3.width / 2), 0, large.cols - int(box3.x + box3.width / 2), large.rows)).clone();
  const auto half = initFeaturePoints(edge, box3 - cv::Point2f(box3.x + box3.width / 2, 0));
  for (const auto& p : half.points) EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y));
}

TEST(LandmarkNet, FallsBackToTheGeometricStagesWithoutItsModel) {
  // A resource folder with everything but the network. The network is loaded once per
  // thread, so the check runs in a fresh thread.
  const fs::path root = fs::temp_directory_path() / ("fc_nolmk_" + std::to_string(::getpid()));
  fs::create_directories(root / "detect");
  for (const auto& e : fs::directory_iterator(detectResourceDir()))
    if (e.path().filename().string().rfind("face_landmark_68", 0) != 0)
      fs::copy_file(e.path(), root / "detect" / e.path().filename(), fs::copy_options::overwrite_existing);
  const std::string old = detectResourceDir().parent_path().string();
  const auto& a = astronaut();  // read before the resource folder moves (it needs the avatar)
  bool usedNet = true, available = true;
  ::setenv("FC_RESOURCE_DIR", root.c_str(), 1);
  std::thread([&] {
    available = LandmarkNet68::available();
    usedNet = initFeaturePoints(a.bgr, a.faceBox).landmarkNet;
  }).join();
  ::setenv("FC_RESOURCE_DIR", old.c_str(), 1);
  fs::remove_all(root);
  EXPECT_FALSE(available);
  EXPECT_FALSE(usedNet);
  EXPECT_THROW(LandmarkNet68(root / "missing.json"), DetectError);
}

TEST(LandmarkNet, BeatsTheGeometricStagesOnDlibTrainingFaces) {
  // The choice of default (FeatureInitOptions::landmarks) was made on these faces.
  const auto xml = test::dlibDir() / "training_with_face_landmarks.xml";
  FC_REQUIRE_FILE(xml);
  BlazeFaceDetector det;
  det.minFaceFraction = 0.06;
  det.largeFacesFirst = false;  // every annotated face of the group photos
  const auto images = readDlibLandmarksXml(xml);
  FeatureInitOptions cnn, geometric;
  cnn.landmarks = LandmarkMethod::Cnn;
  geometric.landmarks = LandmarkMethod::Geometric;
  const auto ec = evaluateLandmarks(images, det, cnn), eg = evaluateLandmarks(images, det, geometric);
  std::cout << "dlib training faces, 12-point error / IOD: cnn " << ec.meanError() << " (frontal "
            << ec.meanError(true) << "), geometric " << eg.meanError() << " (frontal " << eg.meanError(true) << ")\n";
  EXPECT_LT(ec.meanError(), eg.meanError());
  EXPECT_LT(ec.meanError(true), eg.meanError(true));
}

}  // namespace
}  // namespace fc

namespace fc {
namespace {

TEST(CnnPointOffsets, ShippedOffsetsAreSmallAndSymmetric) {
  const CnnPointOffsets* o = CnnPointOffsets::current();
  ASSERT_NE(o, nullptr) << "resources/detect/cnn_point_offsets.yml missing";
  ASSERT_EQ(o->offsets.size(), extendedFeaturePoints().size());
  EXPECT_GT(o->faces, 10);
  const auto& defs = extendedFeaturePoints();
  for (size_t i = 0; i < defs.size(); ++i) {
    // A convention difference, not a different face: well under a tenth of the eye distance.
    EXPECT_LT(cv::norm(o->offsets[i]), 0.1) << defs[i].name;
    const cv::Point2f& m = o->offsets[defs[i].mirror];
    EXPECT_NEAR(o->offsets[i].x, -m.x, 1e-6) << defs[i].name;
    EXPECT_NEAR(o->offsets[i].y, m.y, 1e-6) << defs[i].name;
  }
  // Applying them to a level face of eye-centre distance 100 px moves points by offset × 100.
  std::vector<cv::Point2f> pts(defs.size(), cv::Point2f(200, 200));
  pts[4] = {140, 200}, pts[5] = {160, 200}, pts[12] = pts[14] = {150, 200};  // right eye centre (150, 200)
  pts[6] = {240, 200}, pts[7] = {260, 200}, pts[13] = pts[15] = {250, 200};  // left eye centre (250, 200)
  auto moved = pts;
  o->apply(moved);
  for (size_t i = 0; i < pts.size(); ++i) EXPECT_LT(cv::norm(moved[i] - pts[i] - 100.f * o->offsets[i]), 1e-3);
}

TEST(CnnPointOffsets, TrainingReproducesTheShippedFile) {
  // `facecloner detect train --dlib-training …` writes the shipped file from these faces.
  const auto xml = test::dlibDir() / "training_with_face_landmarks.xml";
  FC_REQUIRE_FILE(xml);
  BlazeFaceDetector det;
  det.minFaceFraction = 0.06;
  det.largeFacesFirst = false;  // every annotated face of the group photos
  det.refineKeypoints = false;  // as train calibrates: the keypoints that level the crop at run time
  const CnnPointOffsets fresh = calibrateCnnPointOffsets(readDlibLandmarksXml(xml), det);
  const CnnPointOffsets* shipped = CnnPointOffsets::current();
  ASSERT_NE(shipped, nullptr);
  EXPECT_EQ(fresh.faces, shipped->faces);
  for (size_t i = 0; i < fresh.offsets.size(); ++i) EXPECT_LT(cv::norm(fresh.offsets[i] - shipped->offsets[i]), 1e-4) << i;
}

}  // namespace
}  // namespace fc

namespace fc {
namespace {

TEST(LandmarkNet, EmptyBoxFallsBackInsteadOfThrowing) {
  const auto& a = astronaut();
  FaceCandidate empty;
  empty.box = cv::Rect2f(100, 100, 0, 0);
  EXPECT_FALSE(cnnLandmarks(a.bgr, empty).has_value());
  EXPECT_FALSE(initFeaturePoints(a.bgr, empty).landmarkNet);
  // A box reaching past the image is padded black, as the network was trained; the points
  // still come out finite.
  FaceCandidate edge;
  edge.box = cv::Rect2f(-40, -40, 120, 120);
  const auto lm = cnnLandmarks(a.bgr, edge);
  ASSERT_TRUE(lm.has_value());
  for (const auto& p : lm->ibug) EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y));
}

}  // namespace
}  // namespace fc
