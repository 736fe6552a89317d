fc_core_module(features feature_points.cpp)
