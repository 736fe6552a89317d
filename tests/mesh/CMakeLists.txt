fc_add_gtest(fc_mesh_tests
  SOURCES load_avatar_mesh_test.cpp save_avatar_mesh_test.cpp atomic_file_test.cpp
  LIBS fc_mesh)
