#pragma once
// Training the detector's resource files (resources/detect/, see its SOURCE.md):
//   skin_model.yml    SkinModel from the astronaut photo (public domain), skin labelled by
//                     the default avatar's fitted mesh (its vt are photo positions)
//   average_face.yml  AverageFace from augmented crops of the same photo's face
//   mean_shape.yml    MeanShape averaged over dlib's *training* annotations (not the test set)
//   keypoint_shape.yml KeypointShape: the same annotations relative to BlazeFace's keypoints
// Run by `facecloner detect train` (docs/detection.md).

#include <filesystem>
#include <vector>

#include <opencv2/core.hpp>

#include "core/detect/average_face.h"
#include "core/detect/dlib_landmarks_xml.h"
#include "core/detect/face_detector.h"
#include "core/detect/keypoint_shape.h"
#include "core/detect/mean_shape.h"
#include "core/detect/skin_model.h"

namespace fc {

struct LabelledFacePhoto {
  cv::Mat bgr;
  cv::Mat skinLabels;                // CV_8U: 255 skin, 128 not skin, 0 unlabelled
  std::vector<cv::Point2f> feature;  // 16 feature points (extendedFeaturePoints() order), pixels
  cv::Rect2f faceBox;                // the cascade detector's box on this photo
};

// The default avatar's photo with labels derived from its mesh: skin = inside the face
// silhouette minus eyes, brows and lips; not skin = well outside the silhouette, except
// below the chin (the neck is skin too). Throws if the avatar files are missing.
LabelledFacePhoto astronautTrainingPhoto();

SkinModel trainSkinModel(const std::vector<LabelledFacePhoto>& photos);

// Positives: `photo`'s face box, augmented (mirror, ±12° tilt, ±8% scale and shift, gamma
// 0.6–1.6), so the average face does not depend on one exact framing or light. The reject
// threshold is set so that 2% of the background windows (not overlapping the face) pass.
AverageFace trainAverageFace(const LabelledFacePhoto& photo, int components = 12);

// Mean of the 16 points and the eye-cascade centres in the box units of `detector`'s boxes,
// over the annotated faces it detects. Throws DetectError if it detects none.
MeanShape calibrateMeanShape(const std::vector<AnnotatedImage>& images, FaceDetector& detector);

// Mean of the 16 points and of the detector's first 4 keypoints in keypoint units
// (keypoint_shape.h), over the annotated faces `detector` finds with keypoints, left-right
// symmetrised. Throws DetectError if there are none.
KeypointShape calibrateKeypointShape(const std::vector<AnnotatedImage>& images, FaceDetector& detector);

}  // namespace fc
