fc_add_gtest(fc_track_tests
  SOURCES
    motion_jacobian_test.cpp
    cylinder_model_test.cpp
    template_registration_test.cpp
    chm_tracker_test.cpp
  LIBS fc_track)

# On frames from the VTK ground-truth renderer: only when it is built (FC_BUILD_STUDIO=ON),
# and under an X display (`xvfb-run -a ctest`).
if(TARGET fc_render)
  fc_add_gtest(fc_track_render_tests SOURCES rendered_sequence_test.cpp LIBS fc_track fc_render fc_synth)
endif()
