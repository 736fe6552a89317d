#include "core/detect/face_model_training.h"

#include <algorithm>
#include <fstream>
#include <random>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/detect/cascade_face_detector.h"
#include "core/detect/face_frame.h"
#include "core/detect/feature_point_init.h"
#include "core/detect/image_utils.h"
#include "core/detect/landmark_evaluation.h"
#include "core/features/feature_points.h"
#include "core/mesh/builtin_avatars.h"
#include "core/mesh/load_avatar_mesh.h"

namespace fc {

namespace {

std::vector<cv::Point> hullOf(const std::vector<cv::Point2f>& all, const std::vector<int>& idx) {
  std::vector<cv::Point> pts, hull;
  for (int i : idx) pts.emplace_back(cvRound(all[i].x), cvRound(all[i].y));
  cv::convexHull(pts, hull);
  return hull;
}

}  // namespace

LabelledFacePhoto astronautTrainingPhoto() {
  const auto objPath = builtinAvatarPath("astronaut_face");
  const AvatarMesh mesh = loadAvatarMesh(objPath);
  if (!mesh.hasTexCoords || mesh.texturePath.empty()) throw DetectError("astronaut avatar has no texture coordinates");
  LabelledFacePhoto out;
  out.bgr = cv::imread(mesh.texturePath.string(), cv::IMREAD_COLOR);
  if (out.bgr.empty()) throw DetectError("cannot read " + mesh.texturePath.string());
  // Each vertex's vt is its photo position (resources/avatars/astronaut_face/SOURCE.md).
  std::vector<cv::Point2f> photo;
  for (auto vh : mesh.mesh.vertices()) {
    const auto t = mesh.mesh.texcoord2D(vh);
    photo.emplace_back(t[0] * out.bgr.cols, (1.f - t[1]) * out.bgr.rows);
  }
  std::ifstream in(objPath.parent_path() / "landmarks.json");
  const auto json = nlohmann::json::parse(in);
  const auto& groups = json.at("groups");
  auto group = [&](const char* name) { return groups.at(name).get<std::vector<int>>(); };

  std::vector<int> all(photo.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = int(i);
  const auto face = hullOf(photo, all);
  cv::Mat inside = cv::Mat::zeros(out.bgr.size(), CV_8U);
  cv::fillConvexPoly(inside, face, 255);
  // Not skin: outside the silhouette dilated by 6% of the image (hair edges and the shadow
  // line are ambiguous), minus a band under the chin for the neck.
  cv::Mat near;
  const int d = out.bgr.cols * 6 / 100;
  cv::dilate(inside, near, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * d + 1, 2 * d + 1)));
  const cv::Rect faceRect = cv::boundingRect(face);
  cv::rectangle(near, cv::Rect(faceRect.x, faceRect.y + faceRect.height / 2, faceRect.width, faceRect.height), 255, -1);
  out.skinLabels = cv::Mat(out.bgr.size(), CV_8U, cv::Scalar(128));
  out.skinLabels.setTo(0, near);
  // Skin: the silhouette, shrunk a little, without the eyes, brows and lips.
  cv::Mat skin;
  cv::erode(inside, skin, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(9, 9)));
  for (const auto& parts : {std::vector<const char*>{"rightEyeUpper0", "rightEyeLower0", "rightEyebrowUpper", "rightEyebrowLower"},
                            std::vector<const char*>{"leftEyeUpper0", "leftEyeLower0", "leftEyebrowUpper", "leftEyebrowLower"},
                            std::vector<const char*>{"lipsUpperOuter", "lipsLowerOuter"}}) {
    std::vector<int> idx;
    for (const char* p : parts) {
      const auto g = group(p);
      idx.insert(idx.end(), g.begin(), g.end());
    }
    cv::Mat hole = cv::Mat::zeros(out.bgr.size(), CV_8U);
    cv::fillConvexPoly(hole, hullOf(photo, idx), 255);
    cv::dilate(hole, hole, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(7, 7)));
    skin.setTo(0, hole);
  }
  out.skinLabels.setTo(255, skin);

  const auto& lm = json.at("landmarks");
  for (const auto& d : extendedFeaturePoints()) out.feature.push_back(photo.at(lm.at(d.landmarkKey).get<int>()));

  CascadeFaceDetector cascade;
  const auto dets = cascade.detect(out.bgr);
  if (dets.empty()) throw DetectError("the cascade finds no face on the astronaut photo");
  out.faceBox = dets.front().box;
  return out;
}

SkinModel trainSkinModel(const std::vector<LabelledFacePhoto>& photos) {
  SkinModel m;
  for (const auto& p : photos) {
    m.addSamples(p.bgr, p.skinLabels);
    // The mirror image adds nothing for colour; brightness-scaled copies add nothing either
    // (rg is intensity-invariant), so each photo is used once.
  }
  m.finish();
  return m;
}

AverageFace trainAverageFace(const LabelledFacePhoto& photo, int components) {
  cv::Mat grey = detail::toGrey(photo.bgr);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> tilt(-12, 12), scale(0.92, 1.08), shift(-0.08, 0.08), gamma(0.6, 1.6);
  const cv::Point2f c(photo.faceBox.x + photo.faceBox.width / 2, photo.faceBox.y + photo.faceBox.height / 2);
  std::vector<cv::Mat> faces;
  for (int i = 0; i < 240; ++i) {
    const double s = scale(rng), side = photo.faceBox.width * s;
    // One draw per statement: two draws in one argument list come out in the compiler's
    // argument order (gcc right to left, clang left to right), which swapped x and y under
    // clang and trained a different face. This order is gcc's, which made the shipped file.
    const double dy = shift(rng);
    const double dx = shift(rng);
    const cv::Point2f cc(c.x + float(dx * side), c.y + float(dy * side));
    // Rotate about the crop centre, then cut the square out at the sampled scale.
    cv::Mat rot = cv::getRotationMatrix2D(cc, tilt(rng), 1.0);
    rot.at<double>(0, 2) += side / 2 - cc.x;
    rot.at<double>(1, 2) += side / 2 - cc.y;
    cv::Mat crop;
    cv::warpAffine(grey, crop, rot, cv::Size(int(side), int(side)), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    if (i % 2) cv::flip(crop, crop, 1);
    cv::Mat lut(1, 256, CV_8U);
    const double g = gamma(rng);
    for (int v = 0; v < 256; ++v) lut.at<uchar>(v) = cv::saturate_cast<uchar>(255 * std::pow(v / 255.0, g));
    cv::LUT(crop, lut, crop);
    faces.push_back(crop);
  }
  AverageFace a = AverageFace::train(faces, components);
  // Background windows of the same photo (flag, suit, shuttle, helmet) at face-like sizes.
  std::vector<double> negative;
  std::uniform_real_distribution<double> u(0, 1);
  while (negative.size() < 2000) {
    const int side = int(photo.faceBox.width * (0.5 + u(rng)));
    const double v = u(rng);  // sequenced as above (gcc's order: the y draw first)
    const double h = u(rng);
    const cv::Rect r(int(h * (grey.cols - side)), int(v * (grey.rows - side)), side, side);
    if (detail::intersectionOverUnion(cv::Rect2f(r), photo.faceBox) > 0.05f) continue;
    const double e = a.windowError(grey(r));
    if (std::isfinite(e)) negative.push_back(e);
  }
  std::sort(negative.begin(), negative.end());
  a.rejectThreshold = negative[negative.size() * 2 / 100];
  return a;
}

MeanShape calibrateMeanShape(const std::vector<AnnotatedImage>& images, FaceDetector& detector) {
  MeanShape m;
  m.points.assign(extendedFeaturePoints().size(), cv::Point2f(0, 0));
  cv::Point2f eyeR(0, 0), eyeL(0, 0);
  int eyeFaces = 0;
  forEachMatchedFace(images, detector, [&](const cv::Mat& bgr, const AnnotatedFace& f, const FaceCandidate& d) {
    auto unit = [&](const cv::Point2f& p) {
      return cv::Point2f((p.x - d.box.x) / d.box.width, (p.y - d.box.y) / d.box.height);
    };
    const auto truth = featurePointsFromIbug68(f.ibug);
    for (size_t k = 0; k < truth.size(); ++k) m.points[k] += unit(truth[k]);
    ++m.faces;
    if (const auto eyes = findEyeCentres(detail::toGrey(bgr), d.box)) {
      eyeR += unit(eyes->first);
      eyeL += unit(eyes->second);
      ++eyeFaces;
    }
  });
  if (m.faces == 0) throw DetectError("calibration: the detector found none of the annotated faces");
  for (auto& p : m.points) p /= float(m.faces);
  m.points = symmetrisedLeftRight(m.points, 1.f);  // box units: x → 1 − x
  if (eyeFaces > 0) {
    eyeR /= float(eyeFaces), eyeL /= float(eyeFaces);
    m.eyeRight = (eyeR + cv::Point2f(1.f - eyeL.x, eyeL.y)) * 0.5f;
    m.eyeLeft = cv::Point2f(1.f - m.eyeRight.x, m.eyeRight.y);
  } else {
    // No eye evidence: the eye centres are the means of each eye's corners and lids.
    m.eyeRight = (m.points[4] + m.points[5] + m.points[12] + m.points[14]) / 4.f;
    m.eyeLeft = (m.points[6] + m.points[7] + m.points[13] + m.points[15]) / 4.f;
  }
  return m;
}

KeypointShape calibrateKeypointShape(const std::vector<AnnotatedImage>& images, FaceDetector& detector) {
  KeypointShape k;
  k.points.assign(extendedFeaturePoints().size(), cv::Point2f(0, 0));
  forEachMatchedFace(
      images, detector,
      [&](const cv::Mat&, const AnnotatedFace& f, const FaceCandidate& d) {
        // The frame of this detection's eye keypoints (FaceFrame's convention).
        const std::complex<double> r(d.keypoints[0].x, d.keypoints[0].y), l(d.keypoints[1].x, d.keypoints[1].y);
        const FaceFrame frame{l - r, (l + r) / 2.0};
        const auto truth = featurePointsFromIbug68(f.ibug);
        for (size_t i = 0; i < truth.size(); ++i) k.points[i] += cv::Point2f(frame.toUnits(truth[i]));
        for (size_t i = 0; i < k.keypoints.size(); ++i) k.keypoints[i] += cv::Point2f(frame.toUnits(d.keypoints[i]));
        ++k.faces;
      },
      [&](const FaceCandidate& d) { return d.keypoints.size() >= k.keypoints.size(); });
  if (k.faces == 0) throw DetectError("calibration: the detector found none of the annotated faces with keypoints");
  for (auto& p : k.points) p /= float(k.faces);
  for (auto& p : k.keypoints) p /= float(k.faces);
  k.points = symmetrisedLeftRight(k.points, 0.f);  // keypoint units: x → −x
  const std::array<int, 4> mirror{1, 0, 2, 3};  // eyes swap; nose and mouth are their own mirrors
  std::array<cv::Point2f, 4> symK{};
  for (int i = 0; i < 4; ++i) {
    const cv::Point2f& q = k.keypoints[mirror[i]];
    symK[i] = (k.keypoints[i] + cv::Point2f(-q.x, q.y)) * 0.5f;
  }
  k.keypoints = symK;
  return k;
}

}  // namespace fc
