# Needs an X display for VTK's offscreen window: run under `xvfb-run -a ctest`.
fc_add_gtest(fc_render_tests
  SOURCES vtk_synthetic_renderer_test.cpp scripted_render_test.cpp
  LIBS fc_render fc_synth fc_mesh)
