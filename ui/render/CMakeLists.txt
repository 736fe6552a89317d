# ui/render: fc_render, the offscreen VTK implementation of core/synth's SyntheticRenderer.
# VTK only (no Qt): usable from tests, benchmarks and the CLI under Xvfb.
add_library(fc_render STATIC vtk_synthetic_renderer.cpp)
target_include_directories(fc_render PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(fc_render PUBLIC cxx_std_17)
target_compile_options(fc_render PRIVATE -Wall -Wextra)
set(FC_RENDER_VTK_MODULES
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  VTK::FiltersCore VTK::IOImage VTK::RenderingCore VTK::RenderingOpenGL2)
target_link_libraries(fc_render PUBLIC fc_synth PRIVATE ${FC_RENDER_VTK_MODULES})
# Registers the OpenGL2 overrides (render window, mapper, texture) in the object factories.
vtk_module_autoinit(TARGETS fc_render MODULES ${FC_RENDER_VTK_MODULES})
