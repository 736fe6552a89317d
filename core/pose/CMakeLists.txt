fc_core_module(pose head_pose.cpp)
target_link_libraries(fc_pose PUBLIC Eigen3::Eigen)
