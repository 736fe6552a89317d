# core/synth: the synthetic ground-truth harness (scripted motions, background, occluder,
# sequence files) and the SyntheticRenderer interface. GUI-free: the VTK renderer that
# implements the interface is ui/render (fc_render).
fc_core_module(synth
  synthetic_head.cpp
  motion_script.cpp
  poses_csv.cpp
  cluttered_background.cpp
  occluder.cpp
  scripted_scene.cpp
  sequence_writer.cpp
  feature_vertices.cpp
  raster_synthetic_renderer.cpp
  face_population.cpp
  face_variation.cpp
  face_mesh_groups.cpp
  expression_field.cpp
  mouth_cavity.cpp
  population_scene.cpp)
target_link_libraries(fc_synth PUBLIC fc_mesh fc_pose fc_features opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(fc_synth PRIVATE FC_SOURCE_POPULATION_DIR="${PROJECT_SOURCE_DIR}/tests/data/population")
