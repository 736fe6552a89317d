fc_core_module(rig
  rig.cpp
  rig_error.cpp
  mesh_hash.cpp
  seed_correspondences.cpp
  cluster_vertices.cpp
  compute_widths.cpp
  rbf_deformer.cpp
  symmetry_plane.cpp
  mirror_correspondence.cpp
  update_rig.cpp
  check_rig.cpp
  rig_io.cpp
  subdivide_mesh.cpp
  recommended_settings.cpp)
target_link_libraries(fc_rig PUBLIC fc_mesh fc_features Eigen3::Eigen nlohmann_json::nlohmann_json OpenMeshTools)
