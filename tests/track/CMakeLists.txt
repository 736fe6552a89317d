fc_add_gtest(fc_track_tests
  SOURCES
    motion_jacobian_test.cpp
    cylinder_model_test.cpp
    template_registration_test.cpp
    chm_tracker_test.cpp
    pose_accuracy_test.cpp
    initial_cylinder_test.cpp
    face_relief_test.cpp
    shading_field_test.cpp
  LIBS fc_track)

# The command line end to end (runs the built facecloner).
fc_add_gtest(fc_track_cli_tests SOURCES track_cli_test.cpp LIBS fc_track opencv_videoio)
add_dependencies(fc_track_cli_tests facecloner)
target_compile_definitions(fc_track_cli_tests PRIVATE FC_FACECLONER_EXE="$<TARGET_FILE:facecloner>")

# On frames from the VTK ground-truth renderer: only when it is built (FC_BUILD_STUDIO=ON),
# and under an X display (`xvfb-run -a ctest`).
if(TARGET fc_render)
  fc_add_gtest(fc_track_render_tests SOURCES rendered_sequence_test.cpp LIBS fc_track fc_detect fc_render fc_synth)
endif()
