# fc_export: takes out to the tools artists use (issue 18) — glTF 2.0 binary with morph
# targets and weight animation (tinygltf), PC2 point cache + rest OBJ, BVH head joint,
# ARKit blendshape weights from δv and Live Link Face's CSV layout, VMC streaming over OSC
# (liblo). GUI-free; Debian packages libtinygltf-dev and liblo-dev.
# Imported targets made global: fc_export is static, so whoever links it (the CLI, the studio,
# tests in other folders) links these too.
find_package(TinyGLTF REQUIRED)
set_target_properties(TinyGLTF::TinyGLTF PROPERTIES IMPORTED_GLOBAL TRUE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBLO REQUIRED IMPORTED_TARGET GLOBAL liblo)
fc_core_module(export
  take.cpp
  morph_targets.cpp
  glb_writer.cpp
  point_cache.cpp
  motion_capture.cpp
  arkit_shapes.cpp
  live_link_csv.cpp
  take_export.cpp
  vmc_stream.cpp)
target_link_libraries(fc_export PUBLIC fc_clone fc_rig fc_mesh fc_features fc_pose Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE TinyGLTF::TinyGLTF PkgConfig::LIBLO)
