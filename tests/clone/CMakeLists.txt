# tests/clone: the cloning pipeline. Tests that render with fc_render need an X display
# (CI runs `xvfb-run -a ctest`).
fc_add_gtest(fc_clone_tests
  SOURCES one_euro_filter_test.cpp bounded_queue_test.cpp frame_sources_test.cpp retargeter_test.cpp
    face_analyser_test.cpp model_motion_transfer_test.cpp clone_pipeline_test.cpp source_failure_test.cpp soak_test.cpp atomic_write_test.cpp
    population_pose_test.cpp clone_progress_test.cpp video_corpus_test.cpp
  LIBS fc_clone)
target_compile_definitions(fc_clone_tests PRIVATE FC_PROGRESS_CORPUS_DIR="${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/fuzz_clone_progress"
  FC_VIDEO_CORPUS_DIR="${PROJECT_SOURCE_DIR}/tests/fuzz/corpus")

if(TARGET fc_render)
  fc_add_gtest(fc_clone_render_tests
    SOURCES clone_accuracy_test.cpp expression_field_evaluation_test.cpp population_recovery_vtk_test.cpp
    LIBS fc_clone fc_render)
  vtk_module_autoinit(TARGETS fc_clone_render_tests MODULES ${VTK_LIBRARIES})
  # The program behind the accuracy tables of docs/cloning.md (not a test).
  add_executable(clone_report clone_report.cpp)
  target_include_directories(clone_report PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(clone_report PRIVATE fc_clone fc_render)
  vtk_module_autoinit(TARGETS clone_report MODULES ${VTK_LIBRARIES})
  # --auto-rig: the rig's points placed by core/autorig instead of landmarks.json (issue 19).
  if(TARGET fc_autorig)
    target_link_libraries(clone_report PRIVATE fc_autorig)
    target_compile_definitions(clone_report PRIVATE FC_HAVE_AUTORIG=1)
  endif()
endif()

# `facecloner clone` end to end: interrupted, killed, resumed, on a truncated video.
if(TARGET facecloner)
  fc_add_gtest(fc_clone_cli_tests SOURCES clone_cli_test.cpp LIBS fc_mesh nlohmann_json::nlohmann_json)
  add_dependencies(fc_clone_cli_tests facecloner)
  target_compile_definitions(fc_clone_cli_tests PRIVATE FC_FACECLONER_EXE="$<TARGET_FILE:facecloner>")
endif()

# Issue 17: expressions on a test face of the population (renders with fc_render).
if(TARGET fc_render)
  fc_add_gtest(fc_clone_population_tests SOURCES population_expression_test.cpp LIBS fc_clone fc_render)
  vtk_module_autoinit(TARGETS fc_clone_population_tests MODULES ${VTK_LIBRARIES})
endif()
# Issue 17: the face prior fitted to the user (the shipped shape model on the test faces).
fc_add_gtest(fc_clone_shape_model_tests SOURCES face_shape_model_test.cpp LIBS fc_clone)
# Issue 17: the LK / landmark-network fusion rule on hand-made points; the eyelid profile on drawn eyes;
# LK blind to the stabilised frame's pixels without a surface (maskNoSurface) on a drawn border;
# the stabilised frame's scale by the eye distance (StabilisedFaceOptions::iodPx).
fc_add_gtest(fc_clone_fusion_tests SOURCES landmark_fusion_test.cpp eyelid_profile_test.cpp feature_tracker_mask_test.cpp
              feature_tracker_extrapolation_test.cpp stabilised_face_scale_test.cpp LIBS fc_clone)

# `facecloner evaluate-pose` end to end on one test face, small and short: the table is printed
# and the population summary line names the method.
if(TARGET facecloner)
  add_test(NAME facecloner_evaluate_pose_prints_the_population_table
    COMMAND facecloner evaluate-pose --faces hopper --renderers raster --sizes 320x240 --motions yaw --frames 30)
  set_tests_properties(facecloner_evaluate_pose_prints_the_population_table PROPERTIES
    PASS_REGULAR_EXPRESSION "chm over all 1 runs: mean rotation error [0-9.]+" LABELS fc_clone_cli_tests)
  add_test(NAME facecloner_evaluate_pose_model_needs_the_training_split
    COMMAND facecloner evaluate-pose --split test --write-landmark-model ${CMAKE_CURRENT_BINARY_DIR}/model.yml)
  set_tests_properties(facecloner_evaluate_pose_model_needs_the_training_split PROPERTIES
    PASS_REGULAR_EXPRESSION "needs --split train" LABELS fc_clone_cli_tests)
endif()
