# tests/export: takes out to other tools (issue 18). The readers are independent of the
# writers: tinygltf for the .glb, hand-written PC2/BVH/CSV parsers; the ARKit mapping on the
# expression ground truth of core/synth.
fc_add_gtest(fc_export_tests SOURCES take_export_test.cpp arkit_shapes_test.cpp vmc_stream_test.cpp
  LIBS fc_export fc_synth TinyGLTF::TinyGLTF PkgConfig::LIBLO)
# The fuzz_glb corpus (seeds and regressions) read back through the test's reader.
target_compile_definitions(fc_export_tests PRIVATE FC_FUZZ_CORPUS_DIR="${PROJECT_SOURCE_DIR}/tests/fuzz/corpus")

# The same files in Blender (skips when blender is missing; scripts/test.sh installs it).
fc_add_gtest(fc_export_blender_tests SOURCES blender_import_test.cpp LIBS fc_export fc_synth)
target_compile_definitions(fc_export_blender_tests PRIVATE
  FC_BLENDER_CHECK_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/blender_check.py")

# The ARKit mapping on tracked δv of a rendered test face (fc_render: an X display).
if(TARGET fc_render)
  fc_add_gtest(fc_export_render_tests SOURCES arkit_tracked_test.cpp LIBS fc_export fc_render fc_synth)
  vtk_module_autoinit(TARGETS fc_export_render_tests MODULES ${VTK_LIBRARIES})
endif()
