fc_core_module(mesh
  avatar_mesh.cpp
  mesh_error.cpp
  load_avatar_mesh.cpp
  check_connectivity.cpp
  check_mesh_file.cpp
  check_om_file.cpp
  save_avatar_mesh.cpp
  atomic_file.cpp
  builtin_avatars.cpp)
target_link_libraries(fc_mesh PUBLIC Eigen3::Eigen OpenMeshCore)
target_compile_definitions(fc_mesh PRIVATE FC_SOURCE_RESOURCE_DIR="${FC_RESOURCE_DIR}")
