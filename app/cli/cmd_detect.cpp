// `facecloner detect`: find faces and place the 12 feature points (core/detect), train the
// detector's resource files, and measure it on annotated faces.
#include "app/cli/args.h"
#include "app/cli/command.h"
#include "core/detect/blazeface_detector.h"
#include "core/detect/cascade_face_detector.h"
#include "core/detect/cnn_point_offsets.h"
#include "core/detect/face_detector.h"
#include "core/detect/face_model_training.h"
#include "core/detect/feature_point_init.h"
#include "core/detect/image_utils.h"
#include "core/detect/part_templates.h"
#include "core/detect/landmark_evaluation.h"
#include "core/clone/video_frame_source.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace fc::cli {
namespace {

const char* kUsage =
    "usage: facecloner detect <image|video> [--json out.json] [--draw out.png]\n"
    "                         [--detector cascade|blazeface|skin-pca] [--max-frames N]\n"
    "                         [--landmarks cnn|geometric] [--no-mirror] [--second-pass] [--no-level-eyes] [--no-relevel]\n"
    "                         [--no-keypoints] [--no-eyes] [--no-eye-match] [--no-mouth] [--no-lips] [--brows]\n"
    "                         [--min-face F] [--no-reframe|--reframe] [--large-faces-first]\n"
    "                         [--cascade haarcascades/<file>.xml [--scale-step S]]\n"
    "       facecloner detect eval <annotations.xml> [--detector …] [--no-…] (as above)\n"
    "       facecloner detect train [--out DIR] [--dlib-training training_with_face_landmarks.xml]\n\n"
    "Find faces and place the 12 MPEG-4 feature points (+4 eyelid points) in each. Prints one\n"
    "line per face: frame, box, score, then the points with their confidence. --draw writes the\n"
    "first frame with boxes and points drawn; --json writes everything. For a video, every frame\n"
    "is processed (up to --max-frames) and the number of frames with a face is reported.\n"
    "Exit status 1 when no frame had a face.\n\n"
    "--landmarks picks how the points are placed: cnn (the 68-point landmark network, the\n"
    "default; falls back to geometric when its model file is missing) or geometric. With cnn,\n"
    "--no-mirror skips the mirrored second opinion (faster, fixed confidences); --second-pass\n"
    "adds a pass re-cropped on the first pass's points (twice the time); --no-level-eyes keeps\n"
    "the crop axis-aligned instead of turning it so BlazeFace's eye keypoints are level (free);\n"
    "--no-relevel skips the extra pass levelled by the network's own eyes, run only when they\n"
    "are still 10 degrees or more off level after the first (a wrong keypoint angle; rare).\n"
    "train takes --no-level-eyes / --no-relevel too, to calibrate the offsets for them.\n"
    "Stages of the geometric points can be switched for comparison: --no-keypoints (BlazeFace\n"
    "keypoint alignment), --no-eyes (eye cascade alignment, used without keypoints),\n"
    "--no-eye-match and --no-mouth (part templates), --no-lips (lip colour), --brows (brow\n"
    "templates, off by default). --min-face is the smallest face searched for (fraction of\n"
    "the shorter image side; BlazeFace and --cascade; for BlazeFace on a 4:3 frame the default\n"
    "0.13 takes two windows, 0.18 one: faster); --no-reframe skips BlazeFace's second pass\n"
    "per face (faster, less precise keypoints; the default with --landmarks cnn, which does\n"
    "not use them; --reframe forces it). --large-faces-first: BlazeFace searches the whole\n"
    "frame letterboxed first and smaller windows only if that finds nobody, as the tracker\n"
    "does (faster; small faces beside a large one are not reported). --cascade picks another\n"
    "OpenCV cascade (path relative to /usr/share/opencv4).\n\n"
    "eval measures on dlib-style annotations (68 iBUG points per face): detection rate and\n"
    "point errors normalised by the inter-ocular distance; lists every point worse than 10 %.\n"
    "train rebuilds resources/detect (skin model, average face and part templates from the\n"
    "astronaut photo; the mean shape from dlib's training annotations, see\n"
    "scripts/fetch-test-data.sh).\n";

std::unique_ptr<FaceDetector> makeDetector(const Args& a);
FeatureInitOptions parseInitOptions(const Args& a);

DetectorKind parseKind(const Args& a) {
  const std::string k = a.valueOr("--detector", toString(defaultDetectorKind()));
  try {
    return detectorKindFromString(k);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

// --cascade picks another OpenCV cascade file (relative to opencvDataDir()) for comparisons.
std::unique_ptr<FaceDetector> makeDetector(const Args& a) {
  if (auto c = a.value("--cascade")) {
    auto d = std::make_unique<CascadeFaceDetector>(*c);
    d->minFaceFraction = a.number("--min-face", d->minFaceFraction);
    d->scaleStep = a.number("--scale-step", d->scaleStep);
    return d;
  }
  const DetectorKind kind = parseKind(a);
  if (kind == DetectorKind::BlazeFace) {
    auto d = std::make_unique<BlazeFaceDetector>();
    d->minFaceFraction = a.number("--min-face", d->minFaceFraction);
    // Re-framing only sharpens the keypoints the geometric stages use.
    const bool geometric = parseInitOptions(a).landmarks == LandmarkMethod::Geometric;
    d->refineKeypoints = a.has("--reframe") || (geometric && !a.has("--no-reframe"));
    // Every face of a group photo, not only the most prominent ones (the tracker's setting).
    d->largeFacesFirst = a.has("--large-faces-first");
    return d;
  }
  return makeFaceDetector(kind);
}

// The feature-point flags, shared by detecting and eval.
FeatureInitOptions parseInitOptions(const Args& a) {
  FeatureInitOptions o;
  try {
    o.landmarks = landmarkMethodFromString(a.valueOr("--landmarks", toString(defaultLandmarkMethod())));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  o.cnnMirror = !a.has("--no-mirror");
  o.cnnSecondPass = a.has("--second-pass");
  o.cnnLevelEyes = !a.has("--no-level-eyes");
  o.cnnRelevel = !a.has("--no-relevel");
  o.useEyeAlignment = !a.has("--no-eyes");
  o.useKeypoints = !a.has("--no-keypoints");
  o.refineEyes = !a.has("--no-eye-match");
  o.refineMouth = !a.has("--no-mouth");
  o.refineBrows = a.has("--brows");
  o.lipColour = !a.has("--no-lips");
  return o;
}

nlohmann::json faceJson(int frame, const FaceCandidate& c, const FeaturePoints2D& fp) {
  nlohmann::json pts = nlohmann::json::array();
  const auto& defs = extendedFeaturePoints();
  for (size_t i = 0; i < fp.points.size(); ++i)
    pts.push_back({{"name", defs[i].name}, {"mpeg4", defs[i].mpeg4Id}, {"x", fp.points[i].x},
                   {"y", fp.points[i].y}, {"confidence", fp.confidence[i]}});
  nlohmann::json keypoints = nlohmann::json::array();  // the detector's own (BlazeFace: 6)
  for (const auto& k : c.keypoints) keypoints.push_back({k.x, k.y});
  return {{"frame", frame}, {"box", {c.box.x, c.box.y, c.box.width, c.box.height}}, {"score", c.score},
          {"eyes_found", fp.eyesFound}, {"keypoints_aligned", fp.keypointsAligned}, {"landmark_net", fp.landmarkNet}, {"detector_keypoints", keypoints},
          {"points", pts}};
}

void draw(cv::Mat& img, const FaceCandidate& c, const FeaturePoints2D& fp) {
  cv::rectangle(img, cv::Rect(c.box), cv::Scalar(0, 255, 0), 2);
  for (size_t i = 0; i < fp.points.size(); ++i) {
    const cv::Scalar colour = i < size_t(kMajorFeatureCount) ? cv::Scalar(0, 0, 255) : cv::Scalar(255, 128, 0);
    cv::circle(img, fp.points[i], std::max(2, int(c.box.width / 60)), colour, -1);
  }
}

int runDetectFile(const Args& args) {
  const std::string input = args.positional()[0];
  const int maxFrames = int(args.number("--max-frames", 1e9));
  const FeatureInitOptions opts = parseInitOptions(args);
  auto detector = makeDetector(args);

  // Checked first: OpenCV would otherwise try every video backend and log each failure.
  if (!std::filesystem::is_regular_file(input)) throw std::runtime_error("no such file: " + input);
  cv::Mat first = cv::imread(input, cv::IMREAD_COLOR);
  // Not an image: a video, read by core's FFmpeg reader as `clone` and `track` read it (a
  // damaged file ends with a FrameSourceError saying why, instead of hanging in a backend).
  std::unique_ptr<VideoFileSource> video;
  if (first.empty()) {
    try {
      video = std::make_unique<VideoFileSource>(input);
    } catch (const FrameSourceError& e) {
      throw std::runtime_error("cannot read image or video: " + input + " (" + e.what() + ")");
    }
  }
  nlohmann::json faces = nlohmann::json::array();
  cv::Mat drawn;
  int frames = 0, framesWithFace = 0;
  double ms = 0;
  for (cv::Mat frame = first; frames < maxFrames; ++frames) {
    if (video) {
      const std::optional<SourceFrame> f = video->next();
      if (!f) break;
      frame = f->image;
    }
    if (frame.empty()) break;
    const auto t0 = std::chrono::steady_clock::now();
    const auto cands = detector->detect(frame);
    std::vector<FeaturePoints2D> fps;
    for (const auto& c : cands) fps.push_back(initFeaturePoints(frame, c, opts));
    ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (!cands.empty()) ++framesWithFace;
    if (frames == 0) drawn = frame.clone();
    for (size_t i = 0; i < cands.size(); ++i) {
      const auto& c = cands[i];
      std::cout << "frame " << frames << " face " << i << " box " << int(c.box.x) << " " << int(c.box.y) << " "
                << int(c.box.width) << " " << int(c.box.height) << " score " << std::setprecision(3) << c.score
                << (fps[i].landmarkNet ? " cnn" : fps[i].keypointsAligned ? " keypoints" : fps[i].eyesFound ? " eyes" : " no-eyes") << "\n";
      for (size_t k = 0; k < size_t(kMajorFeatureCount); ++k)
        std::cout << "  " << std::left << std::setw(24) << extendedFeaturePoints()[k].name << std::right << std::fixed
                  << std::setprecision(1) << std::setw(7) << fps[i].points[k].x << std::setw(7) << fps[i].points[k].y
                  << "  conf " << std::setprecision(2) << fps[i].confidence[k] << std::defaultfloat << "\n";
      faces.push_back(faceJson(frames, c, fps[i]));
      if (frames == 0) draw(drawn, c, fps[i]);
    }
    if (!video) {
      ++frames;
      break;
    }
  }
  if (frames == 0) throw std::runtime_error("no frames in " + input);
  std::cout << "frames " << frames << ", with a face " << framesWithFace << ", detector " << toString(detector->kind())
            << ", " << std::fixed << std::setprecision(2) << ms / frames << " ms/frame\n";
  if (auto j = args.value("--json")) {
    std::ofstream out(*j);
    out << nlohmann::json{{"input", input}, {"detector", toString(detector->kind())}, {"frames", frames},
                          {"frames_with_face", framesWithFace}, {"faces", faces}}
               .dump(1)
        << "\n";
    if (!out) throw std::runtime_error("cannot write " + *j);
  }
  if (auto d = args.value("--draw"))
    if (!cv::imwrite(*d, drawn)) throw std::runtime_error("cannot write " + *d);
  return framesWithFace > 0 ? kExitOk : kExitFailure;
}

int runEval(const Args& args) {
  if (args.positional().size() < 2) throw UsageError("eval needs an annotations file");
  auto detector = makeDetector(args);
  const FeatureInitOptions opts = parseInitOptions(args);
  const auto images = readDlibLandmarksXml(args.positional()[1]);
  const auto t0 = std::chrono::steady_clock::now();
  const auto ev = evaluateLandmarks(images, *detector, opts);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  int frontal = 0, eyes = 0;
  for (const auto& f : ev.faces) frontal += f.frontal, eyes += f.eyesFound;
  std::cout << std::fixed << std::setprecision(1) << "detector " << toString(detector->kind()) << ", landmarks " << toString(opts.landmarks) << ": detected "
            << ev.detectedCount() << "/" << ev.faces.size() << " faces (" << 100 * ev.detectionRate() << "%), "
            << ev.falsePositives << " false positives in " << ev.images << " images, eyes placed by evidence on " << eyes
            << "\n";
  for (const auto& f : ev.faces)
    if (!f.detected)
      std::cout << "missed: box " << f.truthBox.x << " " << f.truthBox.y << " " << f.truthBox.width << " "
                << f.truthBox.height << (f.frontal ? " (frontal)" : " (turned)") << "\n";
  for (bool fr : {false, true}) {
    const auto per = ev.meanErrorPerPoint(fr);
    std::cout << (fr ? "frontal" : "all") << " (" << (fr ? frontal : int(ev.faces.size())) << " faces): mean "
              << 100 * ev.meanError(fr) << "% IOD, worst single point " << 100 * ev.worstError(fr) << "%\n";
    for (size_t k = 0; k < per.size(); ++k)
      std::cout << "  " << std::left << std::setw(24) << extendedFeaturePoints()[k].name << std::right << std::setw(6)
                << 100 * per[k] << "%\n";
  }
  // The points worse than the 10 % goal: where the remaining error is.
  for (const auto& f : ev.faces)
    if (f.detected)
      for (int k = 0; k < kMajorFeatureCount; ++k)
        if (f.pointError[k] > 0.1)
          std::cout << "worst: " << extendedFeaturePoints()[k].name << " " << 100 * f.pointError[k] << "% in face at "
                    << f.truthBox.x << " " << f.truthBox.y << (f.frontal ? " (frontal)" : " (turned)") << "\n";
  // Does confidence mean something? The 12 points' error above and below confidence 0.5.
  const auto split = ev.errorByConfidence(0.5f);
  std::cout << "confidence >= 0.5: " << split.above << " points, mean " << 100 * split.meanAbove << "%; below: "
            << split.below << " points, mean " << 100 * split.meanBelow << "%\n";
  std::cout << "time " << ms / std::max(1, ev.images) << " ms/image (incl. decoding)\n";
  return kExitOk;
}

int runTrain(const Args& args) {
  const std::filesystem::path out = args.valueOr("--out", detectResourceDir().string());
  std::filesystem::create_directories(out);
  const LabelledFacePhoto astronaut = astronautTrainingPhoto();
  trainSkinModel({astronaut}).save(out / "skin_model.yml");
  std::cout << "wrote " << (out / "skin_model.yml").string() << "\n";
  const AverageFace face = trainAverageFace(astronaut);
  face.save(out / "average_face.yml");
  std::cout << "wrote " << (out / "average_face.yml").string() << " (" << face.components()
            << " components, reject threshold " << face.rejectThreshold << ")\n";
  PartTemplates::fromPhoto(detail::toGrey(astronaut.bgr), astronaut.feature).save(out / "part_templates.yml");
  std::cout << "wrote " << (out / "part_templates.yml").string() << "\n";
  if (auto xml = args.value("--dlib-training")) {
    // The dlib photos' faces are 9–13 % of the image side: search down to 6 %.
    CascadeFaceDetector detector;
    detector.minFaceFraction = 0.06;
    const MeanShape m = calibrateMeanShape(readDlibLandmarksXml(*xml), detector);
    m.save(out / "mean_shape.yml");
    std::cout << "wrote " << (out / "mean_shape.yml").string() << " (" << m.faces << " faces)\n";
    BlazeFaceDetector blaze;
    blaze.minFaceFraction = 0.06;
    blaze.refineKeypoints = true;  // the keypoint shape is placed on re-framed keypoints
    blaze.largeFacesFirst = false;  // every annotated face
    const KeypointShape k = calibrateKeypointShape(readDlibLandmarksXml(*xml), blaze);
    k.save(out / "keypoint_shape.yml");
    std::cout << "wrote " << (out / "keypoint_shape.yml").string() << " (" << k.faces << " faces)\n";
    // The landmark network's offsets, found with the detector settings it runs with: no
    // re-framing (makeDetector), so the eye keypoints that level its crop are the same.
    BlazeFaceDetector forNet;
    forNet.minFaceFraction = 0.06;
    forNet.largeFacesFirst = false;  // every annotated face
    forNet.refineKeypoints = false;
    CnnLandmarkOptions cnn;
    cnn.levelEyes = !args.has("--no-level-eyes");
    if (args.has("--no-relevel")) cnn.relevelDegrees = 0;
    const CnnPointOffsets off = calibrateCnnPointOffsets(readDlibLandmarksXml(*xml), forNet, cnn);
    off.save(out / "cnn_point_offsets.yml");
    std::cout << "wrote " << (out / "cnn_point_offsets.yml").string() << " (" << off.faces << " faces)\n";
  }
  return kExitOk;
}

int runDetect(const std::vector<std::string>& argv) {
  Args args(argv, {"--json", "--draw", "--detector", "--max-frames", "--out", "--dlib-training", "--cascade", "--min-face", "--scale-step", "--landmarks"}, {"--no-mirror", "--second-pass", "--no-level-eyes", "--no-relevel", "--reframe", "--large-faces-first", "--no-eyes", "--no-keypoints", "--no-lips", "--no-reframe", "--no-eye-match", "--no-mouth", "--brows"});
  if (args.positional().empty()) throw UsageError("expected an image or video, 'eval' or 'train'");
  const std::string& first = args.positional()[0];
  if (first == "train") return runTrain(args);
  if (first == "eval") return runEval(args);
  return runDetectFile(args);
}

RegisterCommand reg{{"detect", "find faces and their 12 feature points", kUsage, runDetect}};

}  // namespace
}  // namespace fc::cli
