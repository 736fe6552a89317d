# core/autorig: the 12 (+4) feature-point correspondences of a new avatar placed automatically
# (issue 19): the avatar rendered by the CPU renderer from several views, the face detector and
# the landmark network on each render, every point cast back onto the mesh, the views combined.
fc_core_module(autorig
  surface_pick.cpp
  mesh_orientation.cpp
  combine_views.cpp
  auto_place.cpp
  point_offsets.cpp)
target_link_libraries(fc_autorig PUBLIC fc_rig fc_detect fc_synth fc_features fc_mesh fc_pose Eigen3::Eigen)
