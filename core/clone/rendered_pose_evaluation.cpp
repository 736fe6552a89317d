#include "core/clone/rendered_pose_evaluation.h"

#include "core/detect/face_detector.h"
#include "core/detect/feature_point_init.h"
#include "core/track/cylinder_head_tracker.h"
#include "core/track/feature_head_tracker.h"
#include "core/track/initial_cylinder.h"
#include "core/track/landmark_check.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <limits>
#include <stdexcept>

namespace fc {

PoseRunResult runRenderedPoseCase(const ScriptedScene& scene, const PoseRunOptions& o) {
  const PinholeCamera& cam = scene.baseScene().camera;
  std::unique_ptr<HeadTracker> tracker;
  if (o.method == "chm") {
    ChmOptions c;
    c.faceWidthMm = o.faceWidthMm;
    if (o.shadingBasis >= 0) c.registration.shading.basis = o.shadingBasis;
    if (o.highPassFaceShare >= 0) c.highPassFaceShare = o.highPassFaceShare;
    if (o.keyFrameDoubtBelow >= 0) c.keyFrameDoubtBelow = o.keyFrameDoubtBelow;
    if (o.unrecognisedBelow >= 0) c.unrecognisedBelow = o.unrecognisedBelow;
    if (o.recoverFromTemplateMaxJumpDeg >= 0) c.recoverFromTemplateMaxJumpDeg = o.recoverFromTemplateMaxJumpDeg;
    c.reregisterRecovery = o.reregisterRecovery;
    if (o.recoveryReregistrationPasses >= 1) c.recoveryReregistrationPasses = o.recoveryReregistrationPasses;
    tracker = std::make_unique<CylinderHeadTracker>(cam, c);
  } else if (o.method == "features") {
    FeatureOptions f;
    f.faceWidthMm = o.faceWidthMm;
    tracker = std::make_unique<FeatureHeadTracker>(cam, f);
  } else {
    throw std::invalid_argument("unknown tracking method '" + o.method + "' (expected chm or features)");
  }
  // The start and the re-detection of `facecloner track`, so the figures are the command's.
  const std::unique_ptr<FaceDetector> detector = makeFaceDetector();
  FaceDetector* det = detector.get();
  tracker->setRedetector([det](const cv::Mat& f) -> std::optional<cv::Rect> {
    const auto faces = det->detect(f);
    if (faces.empty()) return std::nullopt;
    return cv::Rect(faces[0].box);
  });

  PoseRunResult out;
  PoseErrorAccumulator acc;
  cv::RNG rng(0x5eed);
  std::vector<bool> lost, occluded;
  std::vector<double> trackedErrors;
  HeadPose est0, truth0;
  LandmarkCheck probe;          // the landmark pose measured on its own (options.landmarkPoseError)
  LandmarkCheckState probeState;
  double trackSeconds = 0;
  for (int k = 0; k < scene.frameCount(); ++k) {
    SynthFrame f = scene.frame(k);
    if (o.sensorNoiseGrey > 0) {
      cv::Mat noise(f.image.size(), CV_16SC3);
      rng.fill(noise, cv::RNG::NORMAL, 0, o.sensorNoiseGrey);
      cv::Mat img;
      f.image.convertTo(img, CV_16SC3);
      img += noise;
      img.convertTo(f.image, CV_8UC3);
    }
    if (o.perturb) o.perturb(k, f.image);
    TrackResult r;
    if (k == 0) {
      const auto faces = detector->detect(f.image);
      out.detectorFoundFace = !faces.empty();
      if (!faces.empty()) {
        const std::vector<cv::Point2f> points = initFeaturePoints(f.image, faces[0]).points;
        if (o.landmarkCheck) {
          LandmarkCheck check = landmarkNetworkCheck(faces[0], cam);
          if (o.maxDisagreementDeg > 0) check.maxDisagreementDeg = o.maxDisagreementDeg;
          if (o.suspectPerTurnDeg >= -1) check.suspectPerTurnDeg = o.suspectPerTurnDeg;
          if (o.disagreementPerTurnDeg >= 0) check.disagreementPerTurnDeg = o.disagreementPerTurnDeg;
          if (o.checkEveryFrames > 0) check.everyFrames = o.checkEveryFrames;
          if (o.recoveryPerTurnDeg >= 0) check.recoveryPerTurnDeg = o.recoveryPerTurnDeg;
          tracker->setLandmarkCheck(std::move(check));
        }
        r = tracker->initialise(f.image, initialCylinder(faces[0], points, cam, o.faceWidthMm, 0,
                                                              o.faceRelief ? defaultFaceRelief() : nullptr));
      } else {
        const cv::Rect box = cv::boundingRect(scene.renderer().head().silhouette(nullptr, f.pose, cam));
        r = tracker->initialise(f.image, fitCylinderToFaceBox(box, cam, o.faceWidthMm, 0, kSilhouetteBoxCylinderShare));
      }
      est0 = r.pose;
      truth0 = f.pose;
      if (o.landmarkPoseError && !faces.empty()) {
        probe = landmarkNetworkCheck(faces[0], cam);
        probeState = startLandmarkCheck(probe, f.image, tracker->cylinder(), r.pose, cam);
      }
    } else {
      const auto t0 = std::chrono::steady_clock::now();
      r = tracker->track(f.image);
      trackSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    acc.add(f.pose, r);
    // The reported pose's error whatever the status: a lost frame repeats the last good pose,
    // and a frame reported tracked must be right.
    HeadPose estRel, truthRel;
    estRel.rotation = r.pose.rotation * est0.rotation.conjugate();
    truthRel.rotation = f.pose.rotation * truth0.rotation.conjugate();
    const double err = rotationErrorDeg(estRel, truthRel);
    out.estimated.push_back(estRel.euler());
    if (o.landmarkPoseError) {
      double e = std::numeric_limits<double>::quiet_NaN(), angle = e;
      if (probeState.active())
        if (const auto m = checkLandmarks(probe, probeState, r.pose, cam, f.image).measured) {
          HeadPose mRel;
          mRel.rotation = m->rotation * est0.rotation.conjugate();
          e = rotationErrorDeg(mRel, truthRel);
          angle = rotationErrorDeg(mRel, HeadPose{});
        }
      out.landmarkPoseError.push_back(e);
      out.landmarkPoseAngle.push_back(angle);
    }
    out.truth.push_back(truthRel.euler());
    const bool isLost = r.status == TrackStatus::Lost;
    out.rotationError.push_back(err);
    out.status.emplace_back(toString(r.status));
    out.disagreement.push_back(r.landmarkDisagreement);
    out.quality.push_back(r.quality);
    out.keyFrameQuality.push_back(r.keyFrameQuality);
    out.fromVerifiedDeg.push_back(r.fromVerifiedDeg);
    out.judgedOccluded.push_back(r.occluded);
    out.occludedFraction.push_back(f.occludedFraction);
    lost.push_back(isLost);
    occluded.push_back(f.occludedFraction > 0);
    if (!isLost) trackedErrors.push_back(err);
    if (!isLost && err > o.silentErrorDeg) ++out.silentFailures;
    if (f.occludedFraction >= o.heavyOcclusion) {
      ++out.heavyOccludedFrames;
      out.heavyOccludedLost += isLost;
    }
  }
  out.stats = acc.stats();
  if (!trackedErrors.empty()) {
    const size_t i = std::min(trackedErrors.size() - 1, size_t(0.95 * double(trackedErrors.size())));
    std::nth_element(trackedErrors.begin(), trackedErrors.begin() + std::ptrdiff_t(i), trackedErrors.end());
    out.p95Rotation = trackedErrors[i];
  }
  if (std::find(occluded.begin(), occluded.end(), true) != occluded.end())
    out.framesToRecover = framesToRecover(out.rotationError, lost, occluded);
  out.trackMsPerFrame = scene.frameCount() > 1 ? 1000 * trackSeconds / (scene.frameCount() - 1) : 0;
  return out;
}

}  // namespace fc
