fc_add_gtest(fc_synth_tests
  SOURCES synthetic_head_test.cpp motion_script_test.cpp poses_csv_test.cpp
          cluttered_background_test.cpp occluder_test.cpp sequence_writer_test.cpp
          feature_vertices_test.cpp raster_synthetic_renderer_test.cpp face_variation_test.cpp
          face_population_test.cpp expression_field_test.cpp mouth_cavity_test.cpp
          population_scene_test.cpp
  LIBS fc_synth fc_mesh nlohmann_json::nlohmann_json)
