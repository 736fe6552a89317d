#include "core/detect/part_templates.h"

#include <memory>

#include <opencv2/imgproc.hpp>

#include "core/detect/face_detector.h"
#include "core/detect/face_frame.h"

namespace fc {

namespace {

cv::Rect cropRect(const cv::Rect2d& units) {
  const cv::Point2d tl = unitsToCrop(units.tl()), br = unitsToCrop(units.br());
  return cv::Rect(cv::Point(int(std::lround(tl.x)), int(std::lround(tl.y))),
                  cv::Point(int(std::lround(br.x)), int(std::lround(br.y))));
}

// Bounding box (face units) of some points, padded.
cv::Rect2d unitsBox(const FaceFrame& f, const std::vector<cv::Point2f>& p, const std::vector<int>& idx,
                    double padX, double padY) {
  double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
  for (int i : idx) {
    const cv::Point2d u = f.toUnits(p[i]);
    x0 = std::min(x0, u.x), y0 = std::min(y0, u.y), x1 = std::max(x1, u.x), y1 = std::max(y1, u.y);
  }
  return {x0 - padX, y0 - padY, x1 - x0 + 2 * padX, y1 - y0 + 2 * padY};
}

// The mirror of a box about the face's vertical midline (x → −x).
cv::Rect2d mirrored(const cv::Rect2d& b) { return {-(b.x + b.width), b.y, b.width, b.height}; }

}  // namespace

PartTemplates PartTemplates::fromPhoto(const cv::Mat& grey, const std::vector<cv::Point2f>& p) {
  const FaceFrame f = FaceFrame::fromFeaturePoints(p);
  const cv::Mat crop = canonicalCrop(grey, f);
  cv::Mat flipped;
  cv::flip(crop, flipped, 1);  // the crop is symmetric about its x origin (width = 2 × origin)
  PartTemplates t;
  struct Def {
    const char* name;
    std::vector<int> idx;
    double padX, padY;
  };
  // Pads (face units) take in the surrounding structure that makes a part recognisable:
  // the eye's whites and lids, the brow's skin above and below, the lips' outline.
  const std::vector<Def> defs = {{"eye_right", {4, 5, 12, 14}, 0.08, 0.12},
                                 {"eye_left", {6, 7, 13, 15}, 0.08, 0.12},
                                 {"brow_right", {0, 1}, 0.06, 0.12},
                                 {"brow_left", {2, 3}, 0.06, 0.12},
                                 {"mouth", {8, 9, 10, 11}, 0.10, 0.10}};
  std::vector<cv::Rect2d> boxes;
  for (const auto& d : defs) boxes.push_back(unitsBox(f, p, d.idx, d.padX, d.padY));
  // Symmetric boxes for the pairs (the average of a box and its partner's mirror), so a
  // template and its mirror image cover the same face region.
  for (int pair : {0, 2}) {
    const cv::Rect2d a = boxes[pair], b = mirrored(boxes[pair + 1]);
    const cv::Rect2d avg((a.x + b.x) / 2, (a.y + b.y) / 2, (a.width + b.width) / 2, (a.height + b.height) / 2);
    boxes[pair] = avg;
    boxes[pair + 1] = mirrored(avg);
  }
  {  // the mouth box centred on the midline
    cv::Rect2d& m = boxes[4];
    const double hw = std::max(-m.x, m.x + m.width);
    m.x = -hw, m.width = 2 * hw;
  }
  for (size_t i = 0; i < defs.size(); ++i) {
    const cv::Rect r = cropRect(boxes[i]);
    // Average with the mirror image of the partner part (the mouth is its own partner).
    const size_t partner = i == 4 ? 4 : (i % 2 == 0 ? i + 1 : i - 1);
    // The partner's region, seen in the flipped crop, lies where this part is (the boxes
    // were made symmetric above); its size can differ by a pixel of rounding.
    const cv::Rect pr = cropRect(boxes[partner]);
    const cv::Rect inFlipped(flipped.cols - pr.x - pr.width, pr.y, pr.width, pr.height);
    cv::Mat a, b, avg;
    crop(r).convertTo(a, CV_32F);
    cv::resize(flipped(inFlipped), b, r.size());
    b.convertTo(b, CV_32F);
    avg = (a + b) / 2;
    avg.convertTo(avg, CV_8U);
    t.parts.push_back({defs[i].name, defs[i].idx, boxes[i], avg});
  }
  return t;
}

const PartTemplates* PartTemplates::current() {
  static const std::unique_ptr<PartTemplates> t = []() -> std::unique_ptr<PartTemplates> {
    const auto file = detectResourceDir() / "part_templates.yml";
    if (!std::filesystem::is_regular_file(file)) return nullptr;
    return std::make_unique<PartTemplates>(load(file));
  }();
  return t.get();
}

void PartTemplates::save(const std::filesystem::path& file) const {
  cv::FileStorage fs(file.string(), cv::FileStorage::WRITE);
  if (!fs.isOpened()) throw DetectError("cannot write part templates: " + file.string());
  fs << "crop_scale" << kCropScale << "parts" << "[";
  for (const auto& p : parts) fs << "{" << "name" << p.name << "points" << p.points << "box" << p.box << "patch" << p.patch << "}";
  fs << "]";
}

PartTemplates PartTemplates::load(const std::filesystem::path& file) {
  cv::FileStorage fs;
  if (!std::filesystem::is_regular_file(file) || !fs.open(file.string(), cv::FileStorage::READ))
    throw DetectError("part templates not found: " + file.string());
  double scale = 0;
  fs["crop_scale"] >> scale;
  if (scale != kCropScale) throw DetectError("part templates made for another crop scale: " + file.string());
  PartTemplates t;
  for (const auto& n : fs["parts"]) {
    PartTemplate p;
    n["name"] >> p.name;
    n["points"] >> p.points;
    n["box"] >> p.box;
    n["patch"] >> p.patch;
    if (p.patch.empty() || p.patch.type() != CV_8U) throw DetectError("bad part template in " + file.string());
    t.parts.push_back(std::move(p));
  }
  return t;
}

}  // namespace fc
