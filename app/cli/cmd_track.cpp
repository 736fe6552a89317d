// `facecloner track`: head pose per frame of a video or image sequence (issue 5), written as
// poses.csv; with --truth, the accuracy against a ground-truth poses.csv is printed too.
#include "app/cli/args.h"
#include "app/cli/command.h"
#include "core/clone/image_sequence_source.h"
#include "core/clone/video_frame_source.h"
#include "core/detect/face_detector.h"
#include "core/detect/feature_point_init.h"
#include "core/synth/poses_csv.h"
#include "core/track/cylinder_head_tracker.h"
#include "core/track/face_relief.h"
#include "core/track/feature_head_tracker.h"
#include "core/track/initial_cylinder.h"
#include "core/track/landmark_check.h"
#include "core/track/pose_accuracy.h"

#include <opencv2/videoio.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>

namespace fc::cli {
namespace {

// The frames `track` reads. A video goes through core's FFmpeg reader (VideoFileSource), as
// `clone` and the studio read it: a damaged file ends with an error that says so instead of
// hanging or crashing inside OpenCV's backend (issue 26). A folder is read as an image
// sequence in name order; a printf pattern (frames/f_%03d.png) through OpenCV's image-sequence
// reader only (CAP_IMAGES: no video decoder is involved).
class TrackInput {
 public:
  explicit TrackInput(const std::string& spec) {
    if (std::filesystem::is_directory(spec)) {
      source_ = std::make_unique<ImageSequenceSource>(spec);
    } else if (spec.find('%') != std::string::npos) {
      if (!pattern_.open(spec, cv::CAP_IMAGES)) throw std::runtime_error("cannot open the image sequence '" + spec + "'");
    } else {
      source_ = std::make_unique<VideoFileSource>(spec);
    }
  }
  // The next frame; false at the end. A source that fails part-way throws FrameSourceError.
  bool read(cv::Mat& frame) {
    if (!source_) return pattern_.read(frame) && !frame.empty();
    for (;;) {
      std::optional<SourceFrame> f = source_->next();
      if (!f) return false;
      if (f->image.empty()) continue;  // a frame the decoder dropped: the next one follows
      frame = f->image;
      return true;
    }
  }

 private:
  std::unique_ptr<FrameSource> source_;
  cv::VideoCapture pattern_;
};

const char* kUsage =
    "usage: facecloner track <video|folder|image-pattern> --out poses.csv [--method chm|features]\n"
    "                        [--focal PX] [--box x,y,w,h] [--face-width MM] [--truth poses.csv]\n"
    "                        [--scene scene.csv] [--detector blazeface|cascade|skin-pca]\n"
    "                        [--no-landmark-check] [--no-face-relief] [--shading-basis N]\n\n"
    "Track the head through a video file, a folder of images (name order) or an image sequence\n"
    "(a printf pattern such as frames/frame_%05d.png) and write one row per frame:\n"
    "  frame,qw,qx,qy,qz,tx,ty,tz,yaw_deg,pitch_deg,roll_deg,status\n"
    "q: the head's rotation relative to the first frame (unit quaternion), t: the head centre\n"
    "(the fitted cylinder's centre) in mm, both in OpenCV camera coordinates (x right, y down,\n"
    "z forward); yaw/pitch/roll: R = Ry(yaw)·Rx(pitch)·Rz(roll) about the camera axes, for\n"
    "reading only; status: tracked | lost | recovered (docs/head-pose.md).\n\n"
    "  --method      chm (cylindrical head model, default) or features (LK + solvePnP baseline)\n"
    "  --focal       focal length in pixels (default: the image width); principal point at\n"
    "                the image centre\n"
    "  --box         face box in the first frame; default: the face detector's best face\n"
    "                (it also re-detects after a loss), else a centred box\n"
    "  --detector    the face detector (default: core/detect's default); the cylinder is placed\n"
    "                from its keypoints when it has them (BlazeFace), else from its box\n"
    "  --face-width  the face's width in mm, which sets the metric scale (default 150)\n"
    "  --truth       ground-truth poses.csv (e.g. from `facecloner synth`): print the errors\n"
    "  --scene       with --truth: the sequence's scene.csv (`facecloner synth`); also print the\n"
    "                frames needed to recover after the occluder has left\n"
    "  --no-landmark-check  do not check the pose against the face's own landmarks (by default\n"
    "                every few frames the landmark network's pose must agree, or the frame is\n"
    "                reported lost rather than tracked with a wrong pose: docs/head-pose.md)\n"
    "  --shading-basis  the registration's shading field (0: none, the paper's global gain and\n"
    "                offset; 3: the default, c0 + c1·nx + c2·ny; docs/population.md)\n"
    "  --no-face-relief  track with the bare cylinder (by default the mean face's relief is\n"
    "                fitted onto it when the start comes from the face's feature points:\n"
    "                docs/population.md)\n";

cv::Rect parseBox(const std::string& s) {
  int x, y, w, h;
  char extra;
  if (std::sscanf(s.c_str(), "%d,%d,%d,%d%c", &x, &y, &w, &h, &extra) != 4 || w <= 0 || h <= 0)
    throw UsageError("--box expects x,y,w,h in pixels, got '" + s + "'");
  return {x, y, w, h};
}

// Per frame of scene.csv (`frame,light,light_azimuth_deg,occluder_target,occluded_fraction`):
// whether the occluder hides any of the face.
std::vector<bool> readOccludedFrames(const std::string& file, size_t frames) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read '" + file + "'");
  std::string line;
  std::getline(in, line);  // header
  std::vector<bool> occluded(frames, false);
  while (std::getline(in, line)) {
    int frame = -1;
    double light, azimuth, target, fraction;
    if (std::sscanf(line.c_str(), "%d,%lf,%lf,%lf,%lf", &frame, &light, &azimuth, &target, &fraction) != 5)
      throw std::runtime_error("bad row in '" + file + "': " + line);
    if (frame >= 0 && size_t(frame) < frames) occluded[frame] = fraction > 0;
  }
  return occluded;
}

int runTrack(const std::vector<std::string>& argv) {
  Args args(argv, {"--out", "-o", "--method", "--focal", "--box", "--face-width", "--truth", "--scene", "--detector",
                   "--shading-basis"},
            {"--no-landmark-check", "--no-face-relief"});
  if (args.positional().size() != 1) throw UsageError("expected one video file or image pattern");
  const auto out = args.value("--out") ? args.value("--out") : args.value("-o");
  if (!out) throw UsageError("--out is required");
  const std::string method = args.valueOr("--method", "chm");
  if (method != "chm" && method != "features") throw UsageError("--method must be chm or features");
  const double focal = args.number("--focal", 0);
  const double faceWidth = args.number("--face-width", 150);
  if (focal < 0 || faceWidth <= 0) throw UsageError("--focal and --face-width must be positive");
  DetectorKind detectorKind = defaultDetectorKind();
  if (const auto d = args.value("--detector")) {
    try {
      detectorKind = detectorKindFromString(*d);
    } catch (const std::invalid_argument&) {
      throw UsageError("--detector must be blazeface, cascade or skin-pca");
    }
  }
  const std::optional<cv::Rect> givenBox =
      args.value("--box") ? std::optional<cv::Rect>(parseBox(*args.value("--box"))) : std::nullopt;

  TrackInput input(args.positional()[0]);  // throws FrameSourceError / runtime_error with the reason
  cv::Mat frame;
  if (!input.read(frame)) throw std::runtime_error("no frames in '" + args.positional()[0] + "'");
  const PinholeCamera cam = PinholeCamera::forImage(frame.cols, frame.rows, focal);

  std::unique_ptr<HeadTracker> tracker;
  if (method == "chm") {
    ChmOptions o;
    o.faceWidthMm = faceWidth;
    if (args.value("--shading-basis")) {
      const int basis = int(args.number("--shading-basis", 3));
      if (basis < 0 || basis > 4) throw UsageError("--shading-basis must be 0 (none) to 4");
      o.registration.shading.basis = basis;
    }
    tracker = std::make_unique<CylinderHeadTracker>(cam, o);
  } else {
    FeatureOptions o;
    o.faceWidthMm = faceWidth;
    tracker = std::make_unique<FeatureHeadTracker>(cam, o);
  }

  // The start: a given box (fitted with the tracker's box share), else the detector's best
  // face, placed by initialCylinder from its feature points (initFeaturePoints: the landmark
  // network's), as the cloning pipeline starts, so neither the detector's framing nor its
  // keypoints move the cylinder (docs/head-pose.md); else a centred box.
  // The detector also serves re-detection after a loss.
  std::unique_ptr<FaceDetector> detector;
  try {
    detector = makeFaceDetector(detectorKind);
  } catch (const std::exception& e) {
    std::cerr << "track: no face detector (" << e.what() << ")\n";
  }
  std::optional<CylinderFit> start;
  cv::Rect box;
  if (givenBox) {
    box = *givenBox;
  } else if (detector) {
    const auto faces = detector->detect(frame);
    if (!faces.empty()) {
      start = initialCylinder(faces[0], initFeaturePoints(frame, faces[0]).points, cam, faceWidth, 0,
                              args.has("--no-face-relief") ? nullptr : defaultFaceRelief());
      if (!args.has("--no-landmark-check")) tracker->setLandmarkCheck(landmarkNetworkCheck(faces[0], cam));
    } else {
      std::cerr << "track: the detector found no face in the first frame\n";
    }
  }
  if (!start && box.area() <= 0) {
    box = cv::Rect(frame.cols * 3 / 8, frame.rows / 4, frame.cols / 4, frame.rows / 2);
    std::cerr << "track: using a centred face box " << box.x << "," << box.y << "," << box.width << ","
              << box.height << " (give --box x,y,w,h for a better start)\n";
  }
  if (!start && (box & cv::Rect(0, 0, frame.cols, frame.rows)) != box) throw UsageError("--box lies outside the image");
  if (detector) {
    FaceDetector* d = detector.get();
    tracker->setRedetector([d](const cv::Mat& f) -> std::optional<cv::Rect> {
      const auto faces = d->detect(f);
      if (faces.empty()) return std::nullopt;
      return cv::Rect(faces[0].box);
    });
  }

  std::vector<HeadPose> poses;
  std::vector<std::string> status;
  int lost = 0;
  double trackSeconds = 0;
  std::string damaged;  // why the input ended early, if it did
  do {
    const auto t0 = std::chrono::steady_clock::now();
    const TrackResult r = !poses.empty() ? tracker->track(frame)
                          : start ? tracker->initialise(frame, *start) : tracker->initialise(frame, box);
    trackSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    poses.push_back(r.pose);
    status.push_back(toString(r.status));
    lost += r.status == TrackStatus::Lost;
    try {
      if (!input.read(frame)) break;
    } catch (const FrameSourceError& e) {
      // Keep what was tracked: the poses up to the damage are written, and the exit status says
      // the run is incomplete.
      damaged = e.what();
      break;
    }
  } while (true);

  std::vector<PoseRecord> records = relativePoseRecords(poses);
  for (size_t k = 0; k < records.size(); ++k) records[k].status = status[k];
  writePosesCsv(std::filesystem::path(*out), records);
  std::cout << "track: " << poses.size() << " frames, " << lost << " lost, method " << method << ", "
            << (trackSeconds > 0 ? poses.size() / trackSeconds : 0) << " fps (tracking only) -> " << *out << "\n";
  if (!damaged.empty())
    std::cerr << "track: the input ended early (" << damaged << "); the " << poses.size()
              << " frames read before it are in " << *out << "\n";

  if (const auto truthFile = args.value("--truth")) {
    const std::vector<PoseRecord> truth = readPosesCsv(std::filesystem::path(*truthFile));
    if (truth.size() < records.size()) throw std::runtime_error("--truth has fewer rows than frames");
    PoseErrorAccumulator acc;
    for (size_t k = 0; k < records.size(); ++k) {
      TrackResult r;
      r.pose = poses[k];
      r.status = status[k] == "lost" ? TrackStatus::Lost : TrackStatus::Tracked;
      acc.add(truth[k].pose, r);
    }
    const PoseErrorStats s = acc.stats();
    std::vector<double> rotationError;
    std::vector<bool> lostFrames;
    {
      PoseErrorAccumulator perFrame;
      for (size_t k = 0; k < records.size(); ++k) {
        TrackResult r;
        r.pose = poses[k];
        r.status = status[k] == "lost" ? TrackStatus::Lost : TrackStatus::Tracked;
        perFrame.add(truth[k].pose, r);
        rotationError.push_back(perFrame.lastRotationError());
        lostFrames.push_back(r.status == TrackStatus::Lost);
      }
    }
    std::printf("error (mean/max): yaw %.2f/%.2f  pitch %.2f/%.2f  roll %.2f/%.2f deg  rotation %.2f/%.2f deg  "
                "translation %.1f/%.1f mm  lost %d  final rotation %.2f deg\n",
                s.meanYaw, s.maxYaw, s.meanPitch, s.maxPitch, s.meanRoll, s.maxRoll, s.meanRotation, s.maxRotation,
                s.meanTranslation, s.maxTranslation, s.lostFrames, s.finalRotation);
    if (const auto sceneFile = args.value("--scene")) {
      const std::vector<bool> occluded = readOccludedFrames(*sceneFile, records.size());
      const int recover = framesToRecover(rotationError, lostFrames, occluded);
      if (std::find(occluded.begin(), occluded.end(), true) == occluded.end()) std::printf("no occluder in the scene\n");
      else if (recover < 0) std::printf("frames to recover after the occluder: never\n");
      else std::printf("frames to recover after the occluder: %d\n", recover);
    }
  }
  return damaged.empty() ? kExitOk : kExitFailure;
}

RegisterCommand reg{{"track", "head pose per frame (cylinder model or feature baseline)", kUsage, runTrack}};

}  // namespace
}  // namespace fc::cli
