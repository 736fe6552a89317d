fc_add_gtest(fc_track_tests
  SOURCES
    motion_jacobian_test.cpp
    cylinder_model_test.cpp
    template_registration_test.cpp
    chm_tracker_test.cpp
  LIBS fc_track)
