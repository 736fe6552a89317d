add_library(fc_rig_experiment STATIC width_experiment.cpp)
target_include_directories(fc_rig_experiment PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fc_rig_experiment PUBLIC fc_rig)

# The program behind the tables and the plot of docs/width-rules.md (not a test).
add_executable(width_rules_report width_rules_report.cpp)
target_link_libraries(width_rules_report PRIVATE fc_rig_experiment opencv_core opencv_imgproc opencv_imgcodecs)
target_include_directories(width_rules_report PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(width_rules_report PRIVATE FC_SOURCE_RESOURCE_DIR="${FC_RESOURCE_DIR}")

fc_add_gtest(fc_rig_tests
  SOURCES
    rbf_deformer_test.cpp
    cluster_vertices_test.cpp
    compute_widths_test.cpp
    mirror_correspondence_test.cpp
    rig_io_test.cpp
    seed_correspondences_test.cpp
    width_experiment_test.cpp
  LIBS fc_rig_experiment)
# The same RBF tests on the portable frame kernel (the default run takes the AVX2 one when it can).
add_test(NAME RbfDeformer.PortableKernel COMMAND fc_rig_tests --gtest_filter=RbfDeformer.*)
set_tests_properties(RbfDeformer.PortableKernel PROPERTIES ENVIRONMENT FC_RIG_PORTABLE_KERNEL=1 LABELS fc_rig_tests)

# The CLI end to end (needs the facecloner executable from app/).
if(TARGET facecloner)
  fc_add_gtest(fc_rig_cli_tests SOURCES cli_rig_test.cpp LIBS fc_rig)
  add_dependencies(fc_rig_cli_tests facecloner)
  target_compile_definitions(fc_rig_cli_tests PRIVATE FC_FACECLONER="$<TARGET_FILE:facecloner>")
endif()
