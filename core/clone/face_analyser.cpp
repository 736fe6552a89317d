#include "core/clone/face_analyser.h"

#include "core/clone/face_shape_model.h"

#include "core/track/landmark_check.h"

#include "core/detect/face_detector.h"
#include "core/detect/feature_point_init.h"
#include "core/features/feature_points.h"
#include "core/track/face_relief.h"
#include "core/track/initial_cylinder.h"

#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cmath>

namespace fc {
namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

const cv::Point2f kAbsent(NAN, NAN);

}  // namespace

FaceInitialiser detectorInitialiser() {
  std::shared_ptr<FaceDetector> det = makeFaceDetector();
  return [det](const cv::Mat& bgr) -> std::optional<FaceInit> {
    const auto faces = det->detect(bgr);
    if (faces.empty()) return std::nullopt;
    const cv::Rect2f box = faces.front().box;
    FaceInit init;
    init.box = cv::Rect(box) & cv::Rect(0, 0, bgr.cols, bgr.rows);
    init.points = initFeaturePoints(bgr, faces.front()).points;  // the landmark network's, else the geometric stages'
    init.candidate = faces.front();
    return init;
  };
}

FaceRedetector detectorRedetector() {
  std::shared_ptr<FaceDetector> det = makeFaceDetector();
  return [det](const cv::Mat& bgr) -> std::optional<cv::Rect> {
    const auto faces = det->detect(bgr);
    if (faces.empty()) return std::nullopt;
    const cv::Rect box = cv::Rect(faces.front().box) & cv::Rect(0, 0, bgr.cols, bgr.rows);  // as detectorInitialiser's
    if (box.area() <= 0) return std::nullopt;
    return box;
  };
}

TrackerFactory namedTracker(const std::string& method) {
  return [method](const PinholeCamera& cam) { return makeHeadTracker(method, cam); };
}

const char* toString(CloneStatus s) {
  switch (s) {
    case CloneStatus::Searching: return "searching";
    case CloneStatus::Calibrating: return "calibrating";
    case CloneStatus::Tracking: return "tracking";
    case CloneStatus::Lost: return "lost";
  }
  return "?";
}

FaceAnalyser::FaceAnalyser(TrackerFactory trackers, FaceInitialiser initialiser, AnalyserOptions options,
                           std::shared_ptr<const FaceShapePrior> prior)
    : trackers_(std::move(trackers)), init_(std::move(initialiser)), opt_(options), prior_(std::move(prior)),
      features_(options.lk), fusion_(options.fusion), eyelids_(options.eyelids), calibration_(options.calibrationFrames) {}

void FaceAnalyser::recalibrate() {
  calibration_.restart();
  if (landmarks_) fusion_.reset(neutralStab_, iodStabilisedPx());
  filter_.reset();
}

void FaceAnalyser::reset() {
  tracker_.reset();
  face_.reset();
}

double FaceAnalyser::iodStabilisedPx() const {
  return cv::norm(neutralStab_[size_t(kRightEyeOuter)] - neutralStab_[size_t(kLeftEyeOuter)]);
}

bool FaceAnalyser::start(const SourceFrame& frame, Analysis& a) {
  const auto init = init_ ? init_(frame.image) : std::nullopt;
  if (!init || init->box.area() <= 0) return false;
  const PinholeCamera cam = PinholeCamera::forImage(frame.image.cols, frame.image.rows);
  CylinderModel cylinder, trackerModel;
  if (opt_.poseFromTruth) {
    if (!frame.truePose) return false;
    neutralPose_ = *frame.truePose;
    cylinder = opt_.truthCylinder;
  } else {
    tracker_ = trackers_(cam);
    // When the face is lost (it left the frame, the camera went dark), the tracker searches
    // again with the same face finder that started it, not only around the last pose.
    if (opt_.redetector) {
      tracker_->setRedetector(opt_.redetector);
    } else if (init_) {
      tracker_->setRedetector([find = init_](const cv::Mat& f) -> std::optional<cv::Rect> {
        const auto i = find(f);
        if (!i || i->box.area() <= 0) return std::nullopt;
        return i->box;
      });
    }
    // The pose is checked against the face's own landmarks, so a wrong lock is reported
    // lost rather than driving the avatar (core/track/landmark_check.h, issue 16).
    if (opt_.landmarkCheck && init->candidate) tracker_->setLandmarkCheck(landmarkNetworkCheck(*init->candidate, cam));
    // From the detector's face: the cylinder placed from the feature points (else its
    // keypoints, else its box: initial_cylinder.h), so neither the detector's framing nor
    // its keypoints' jitter moves the start.
    const TrackResult r = init->candidate
                              ? tracker_->initialise(frame.image,
                                                     initialCylinder(*init->candidate,
                                                                     init->cylinderPoints.empty() ? init->points
                                                                                                  : init->cylinderPoints,
                                                                     cam, 150, 0,
                                                                     opt_.faceRelief ? defaultFaceRelief() : nullptr))
                              : tracker_->initialise(frame.image, init->box);
    neutralPose_ = r.pose;
    cylinder = tracker_->cylinder();
    // The pose comes from the tracker's face relief, the stabilised face stays on the bare
    // cylinder: mapped onto the relief, the expression reading on a test face fell (field
    // expressions, voc001009_woman: gain 0.87 → 0.56, jaw open 0.91 → 0.32), while the
    // relief's pose with the cylinder's stabilisation keeps it (population_expression_test).
    trackerModel = cylinder;
    cylinder.relief.reset();
  }
  std::vector<cv::Point2f> pts = init->points;
  pts.resize(extendedFeaturePoints().size(), kAbsent);
  userPrior_ = prior_;
  if (prior_ && opt_.fitShapePrior && opt_.stabilised.useShapePrior)
    if (const auto model = defaultFaceShapeModel())
      userPrior_ = std::make_shared<const FaceShapePrior>(fitFaceShape(*model, pts, opt_.shapeFitNoiseIod));
  face_ = std::make_unique<StabilisedFace>(cylinder, neutralPose_, cam, cv::Rect2d(init->box), pts, userPrior_.get(),
                                           opt_.stabilised, trackerModel.relief ? &trackerModel : nullptr);
  neutralStab_.clear();
  for (const auto& p : pts) neutralStab_.push_back(std::isfinite(p.x) ? face_->toStabilised(p) : kAbsent);
  iodMm_ = faceInterOcularMm(*face_, neutralStab_);
  face_->warp(grey_, neutralPose_, stab_);
  features_.reset(stab_, neutralStab_, opt_.lk.maskNoSurface ? face_->surfaceMask() : cv::Mat());
  eyelids_.reset(stab_, neutralStab_);
  neutralImage_ = stab_.clone();
  if (opt_.fusion.enabled && !landmarks_ && StabilisedLandmarks::available())
    landmarks_ = std::make_unique<StabilisedLandmarks>(opt_.fusion.mirror);
  if (landmarks_) {
    const cv::Point2f lo = face_->toStabilised(cv::Point2f(float(init->box.x), float(init->box.y)));
    const cv::Point2f hi = face_->toStabilised(cv::Point2f(float(init->box.br().x), float(init->box.br().y)));
    landmarks_->setNeutral(stab_, cv::Rect2f(lo, hi), neutralStab_);
    fusion_.reset(neutralStab_, iodStabilisedPx());
  }
  calibration_.setFrames(opt_.calibrationFrames);
  calibration_.restart();
  filter_.reset();
  lastDv_ = zeroFeatureTable();
  a.pose = neutralPose_;
  a.trackStatus = TrackStatus::Tracked;
  a.quality = 1;
  return true;
}

Analysis FaceAnalyser::analyse(const SourceFrame& frame, bool smoothing, const OneEuroSettings& filterSettings) {
  Analysis a;
  // One grey image per frame, shared by the warp and the head tracker.
  if (frame.image.channels() == 3)
    cv::cvtColor(frame.image, grey_, cv::COLOR_BGR2GRAY);
  else if (frame.image.channels() == 4)
    cv::cvtColor(frame.image, grey_, cv::COLOR_BGRA2GRAY);
  else
    grey_ = frame.image;

  auto t0 = std::chrono::steady_clock::now();
  bool first = false;
  if (!face_) {
    if (!start(frame, a)) {
      a.status = CloneStatus::Searching;
      a.poseMs = msSince(t0);
      a.confidence.assign(extendedFeaturePoints().size(), 0.f);
      a.imagePoints.assign(extendedFeaturePoints().size(), kAbsent);
      return a;
    }
    first = true;
  } else if (opt_.poseFromTruth) {
    // A frame without truth is a frame where the "tracker" has no pose: lost.
    a.pose = frame.truePose ? *frame.truePose : neutralPose_;
    a.trackStatus = frame.truePose ? TrackStatus::Tracked : TrackStatus::Lost;
    a.quality = frame.truePose ? 1 : 0;
  } else {
    const TrackResult r = tracker_->track(frame.image, grey_);
    a.pose = r.pose;
    a.trackStatus = r.status;
    a.quality = r.quality;
  }
  a.poseMs = msSince(t0);
  a.neutralPose = neutralPose_;
  a.faceIodMm = iodMm_;
  const double dt = first ? 0 : std::max(1e-3, frame.timeSec - lastT_);
  lastT_ = frame.timeSec;

  if (a.trackStatus == TrackStatus::Lost) {
    // No pose, so the stabilised frame means nothing: ease toward neutral, keep the last
    // feature positions (LK resumes from them on recovery, anchored to the neutral template).
    a.status = CloneStatus::Lost;
    lastDv_ *= std::exp(-dt / std::max(1e-3, opt_.lostEaseSec));
    a.dv = lastDv_;
    a.confidence.assign(extendedFeaturePoints().size(), 0.f);
    a.imagePoints.assign(extendedFeaturePoints().size(), kAbsent);
    filter_.reset();
    return a;
  }

  t0 = std::chrono::steady_clock::now();
  a.facePose = !opt_.poseFromTruth && opt_.transferTrackerMotion ? face_->facePose(a.pose) : a.pose;
  if (!first) face_->warp(grey_, a.facePose, stab_, opt_.occlusionFill ? &neutralImage_ : nullptr, &neutralImage_);
  const bool calibrating = calibration_.calibrating();  // this frame is one of the neutral ones
  std::vector<TrackedPoint> tracked = first ? features_.points() : features_.track(stab_);
  // The lids from their edges where the eye shows them (eyelid_profile.h), LK's elsewhere.
  if (!first) eyelids_.measure(stab_, tracked);
  if (landmarks_) {
    // During calibration the network's readings make its neutral; after it they are fused.
    const auto reading = landmarks_->read(stab_);
    if (calibrating) {
      fusion_.addNeutral(reading.points);
    } else {
      tracked = fusion_.fuse(tracked, reading.points);
      if (opt_.fusion.reseedLk) {
        std::vector<cv::Point2f> seeds;
        for (const auto& p : tracked) seeds.push_back(p.position);
        features_.reseed(seeds);
      }
    }
  }
  a.featuresMs = msSince(t0);
  t0 = std::chrono::steady_clock::now();
  std::vector<bool> measured;
  a.dvRaw = expressionDisplacements(*face_, neutralStab_, tracked, iodMm_, &measured);
  if (opt_.removeResidualMotion) {
    Eigen::RowVector3d residual = Eigen::RowVector3d::Zero();
    int n = 0;
    for (int f = kRightEyeOuter; f <= kLeftEyeOuter; ++f)  // 3.12, 3.8, 3.11, 3.7
      if (size_t(f) < tracked.size() && measured[size_t(f)] && tracked[size_t(f)].confidence >= 0.25f) {
        residual += a.dvRaw.row(f);
        ++n;
      }
    if (n >= 2) {
      residual /= n;
      // Only from the rows that were measured: an unmeasured row is zero, not a displacement,
      // and subtracting the residual from it made every unmeasured point read −residual
      // (both outer brows one number on the kphotoalbum clip, issue 20 item 10).
      for (size_t f = 0; f < measured.size(); ++f)
        if (measured[f]) a.dvRaw.row(int(f)) -= residual;
    }
  }
  FeatureTable dv = calibration_.apply(a.dvRaw);
  if (smoothing) {
    filter_.setSettings(filterSettings);
    dv = filter_.filter(dv, frame.timeSec);
  }
  a.dv = dv;
  lastDv_ = dv;
  a.confidence.resize(tracked.size());
  a.imagePoints.resize(tracked.size());
  for (size_t f = 0; f < tracked.size(); ++f) {
    a.confidence[f] = tracked[f].confidence;
    const auto X = std::isfinite(neutralStab_[f].x) ? face_->headPoint(tracked[f].position) : std::nullopt;
    a.imagePoints[f] = X ? face_->imagePoint(*X, a.facePose) : kAbsent;
  }
  a.parametersMs = msSince(t0);
  a.status = calibrating ? CloneStatus::Calibrating : CloneStatus::Tracking;
  return a;
}

}  // namespace fc
