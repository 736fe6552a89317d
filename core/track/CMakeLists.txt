# fc_track: head pose tracking (paper §2): the cylindrical head model tracker and the
# feature-based baseline behind one interface, plus the OpenCV-only ground-truth sequence
# used by the tests and the benchmark.
fc_core_module(track
  cylinder_model.cpp
  face_relief.cpp
  motion_jacobian.cpp
  tracking_pyramid.cpp
  cylinder_template.cpp
  robust_weights.cpp
  shading_field.cpp
  template_registration.cpp
  cylinder_head_tracker.cpp
  feature_head_tracker.cpp
  make_head_tracker.cpp
  initial_cylinder.cpp
  synthetic_face_sequence.cpp
  pose_accuracy.cpp
  synthetic_evaluation.cpp
  frontal_face_warp.cpp
  landmark_check.cpp
  landmark_pose.cpp)
# fc_detect for FaceCandidate (initial_cylinder.h: the start from any detector's face).
target_link_libraries(fc_track PUBLIC fc_pose fc_mesh fc_detect Eigen3::Eigen
  opencv_core opencv_imgproc opencv_imgcodecs opencv_video opencv_calib3d)
