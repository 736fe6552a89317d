# Needs an X display for VTK's offscreen window: run under `xvfb-run -a ctest`.
# Only with the VTK renderer (FC_BUILD_STUDIO=ON builds ui/render).
if(NOT TARGET fc_render)
  return()
endif()
fc_add_gtest(fc_render_tests
  SOURCES vtk_synthetic_renderer_test.cpp scripted_render_test.cpp mouth_cavity_render_test.cpp
  LIBS fc_render fc_synth fc_mesh)

# The command line end to end: a tiny sequence, and a bad motion name as a usage error (exit 2).
add_test(NAME facecloner_synth_writes_a_sequence
  COMMAND facecloner synth --motion yaw --frames 5 --size 160x120 --out ${CMAKE_CURRENT_BINARY_DIR}/synth_cli)
set_tests_properties(facecloner_synth_writes_a_sequence PROPERTIES
  PASS_REGULAR_EXPRESSION "wrote 5 frames of 'yaw' \\(160x120, focal 160 px" LABELS fc_render_tests)
add_test(NAME facecloner_synth_rejects_unknown_motion
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:facecloner> -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_usage_error.cmake)
set_tests_properties(facecloner_synth_rejects_unknown_motion PROPERTIES LABELS fc_render_tests)
