# fc_clone: the expression cloning pipeline (paper §3.2, §4): frame sources, feature tracking
# in the pose-stabilised face frame, animation parameters δv (eq. 13–16), One-Euro smoothing,
# retargeting onto a rig, and the concurrent capture → analysis → deformation pipeline.
# GUI-free: the synthetic frame source takes core/synth's SyntheticRenderer interface.
fc_core_module(clone
  one_euro_filter.cpp
  video_frame_source.cpp
  ffmpeg_video_reader.cpp
  image_sequence_source.cpp
  synthetic_frame_source.cpp
  known_expressions.cpp
  face_shape_prior.cpp
  face_shape_model.cpp
  stabilised_face.cpp
  model_motion_transfer.cpp
  feature_tracker.cpp
  eyelid_profile.cpp
  stabilised_landmarks.cpp
  landmark_fusion.cpp
  animation_parameters.cpp
  retargeter.cpp
  face_analyser.cpp
  clone_pipeline.cpp
  clone_evaluation.cpp
  clone_recorder.cpp
  atomic_write.cpp
  input_fingerprint.cpp
  clone_progress.cpp
  soak.cpp
  population_soak.cpp
  rendered_pose_evaluation.cpp)
target_link_libraries(fc_clone PUBLIC fc_track fc_detect fc_synth fc_rig fc_features fc_pose fc_mesh
  Eigen3::Eigen Threads::Threads nlohmann_json::nlohmann_json opencv_core opencv_imgproc opencv_imgcodecs opencv_video opencv_videoio)
# Video files are decoded by FFmpeg's libraries directly (ffmpeg_video_reader.h: OpenCV 4.6's
# FFmpeg backend over-reads on damaged files). The same libraries OpenCV's backend links.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FC_FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil libswscale)
target_link_libraries(fc_clone PRIVATE PkgConfig::FC_FFMPEG)
