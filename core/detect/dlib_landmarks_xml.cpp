#include "core/detect/dlib_landmarks_xml.h"

#include <fstream>
#include <regex>
#include <sstream>

#include "core/detect/face_detector.h"
#include "core/features/feature_points.h"

namespace fc {

namespace {

// Attribute value of a tag (single or double quotes), empty if absent. A plain scan, not a
// regex: it runs for every attribute of thousands of <part> tags.
std::string attr(const std::string& tag, const std::string& name) {
  for (size_t at = tag.find(name); at != std::string::npos; at = tag.find(name, at + 1)) {
    const bool wordStart = at > 0 && (tag[at - 1] == ' ' || tag[at - 1] == '\t' || tag[at - 1] == '\n');
    size_t i = at + name.size();
    while (i < tag.size() && tag[i] == ' ') ++i;
    if (!wordStart || i >= tag.size() || tag[i] != '=') continue;
    ++i;
    while (i < tag.size() && tag[i] == ' ') ++i;
    if (i >= tag.size() || (tag[i] != '\'' && tag[i] != '"')) continue;
    const size_t end = tag.find(tag[i], i + 1);
    if (end == std::string::npos) return {};
    return tag.substr(i + 1, end - i - 1);
  }
  return {};
}

int intAttr(const std::string& tag, const std::string& name) {
  const std::string v = attr(tag, name);
  return v.empty() ? 0 : std::stoi(v);
}

}  // namespace

// Hand-written: the project has no XML library in core/ and the format is three tags deep;
// a tag-level regex scan is enough and keeps the dependency list short.
std::vector<AnnotatedImage> readDlibLandmarksXml(const std::filesystem::path& xml) {
  std::ifstream in(xml);
  if (!in) throw DetectError("cannot read annotations: " + xml.string());
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const std::regex tagRe("<(image|box|part)\\b[^>]*>");
  std::vector<AnnotatedImage> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), tagRe); it != std::sregex_iterator(); ++it) {
    const std::string tag = (*it)[0].str(), kind = (*it)[1].str();
    if (kind == "image") {
      out.push_back({xml.parent_path() / attr(tag, "file"), {}});
    } else if (kind == "box") {
      if (out.empty()) throw DetectError("box outside an image in " + xml.string());
      AnnotatedFace f;
      f.box = cv::Rect(intAttr(tag, "left"), intAttr(tag, "top"), intAttr(tag, "width"), intAttr(tag, "height"));
      f.ignore = attr(tag, "ignore") == "1";
      out.back().faces.push_back(f);
    } else {
      if (out.empty() || out.back().faces.empty()) throw DetectError("part outside a box in " + xml.string());
      auto& pts = out.back().faces.back().ibug;
      const int idx = std::stoi(attr(tag, "name"));
      if (idx < 0 || idx >= 68) throw DetectError("part index out of range in " + xml.string());
      if (int(pts.size()) < 68) pts.resize(68, cv::Point2f(-1, -1));
      pts[idx] = cv::Point2f(float(intAttr(tag, "x")), float(intAttr(tag, "y")));
    }
  }
  return out;
}

std::vector<cv::Point2f> featurePointsFromIbug68(const std::vector<cv::Point2f>& ibug) {
  CV_Assert(ibug.size() == 68);
  std::vector<cv::Point2f> out;
  for (const auto& d : extendedFeaturePoints()) out.push_back(ibug[d.ibug68 - 1]);
  return out;
}

}  // namespace fc
