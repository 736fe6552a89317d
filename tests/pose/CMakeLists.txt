fc_add_gtest(fc_pose_tests SOURCES head_pose_test.cpp LIBS fc_pose)
