fc_add_gtest(fc_detect_tests
  SOURCES
    skin_model_test.cpp
    average_face_test.cpp
    face_detector_test.cpp
    blazeface_test.cpp
    lip_colour_test.cpp
    feature_point_init_test.cpp
    landmark_net_test.cpp
    dlib_landmarks_test.cpp
    webcam_video_test.cpp
  LIBS fc_detect opencv_videoio)
