fc_core_module(detect
  face_detector.cpp
  image_utils.cpp
  cascade_face_detector.cpp
  blazeface_decoding.cpp
  blazeface_detector.cpp
  keypoint_shape.cpp
  skin_model.cpp
  skin_regions.cpp
  average_face.cpp
  skin_pca_face_detector.cpp
  mean_shape.cpp
  feature_point_init.cpp
  tfjs_weights.cpp
  landmark_net.cpp
  cnn_landmarks.cpp
  cnn_point_offsets.cpp
  local_refinement.cpp
  lip_colour.cpp
  face_frame.cpp
  part_templates.cpp
  dlib_landmarks_xml.cpp
  landmark_evaluation.cpp
  face_model_training.cpp)
# videoio and nlohmann_json are public because the detect command and tests read videos and
# write JSON next to this module's types.
target_link_libraries(fc_detect PUBLIC fc_features fc_mesh
  opencv_core opencv_imgproc opencv_imgcodecs opencv_objdetect opencv_dnn opencv_videoio
  nlohmann_json::nlohmann_json)
target_include_directories(fc_detect SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
