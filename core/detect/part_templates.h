#pragma once
// Appearance templates of the face parts (eyes, brows, mouth) in the canonical face frame
// (face_frame.h), cut from the public-domain astronaut photo and averaged with their mirror
// images, so the local search (local_refinement.h) can find each part by normalised
// cross-correlation — the paper's "template matching", applied per part.

#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace fc {

struct PartTemplate {
  std::string name;         // "eye_right", "brow_left", "mouth", …
  std::vector<int> points;  // indices into extendedFeaturePoints() that move with the part
  cv::Rect2d box;           // where the template was cut, face units
  cv::Mat patch;            // CV_8U, canonical-crop pixels
};

struct PartTemplates {
  std::vector<PartTemplate> parts;

  // Cut from a grey photo whose 16 feature points are known.
  static PartTemplates fromPhoto(const cv::Mat& grey, const std::vector<cv::Point2f>& points);
  // resources/detect/part_templates.yml; nullptr if the file is not there. Cached.
  static const PartTemplates* current();

  void save(const std::filesystem::path& file) const;
  static PartTemplates load(const std::filesystem::path& file);  // throws DetectError
};

}  // namespace fc
