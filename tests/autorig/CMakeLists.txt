# The auto-placement report (figures for docs/autorig.md; parameters chosen on training faces).
add_executable(fc_autorig_report autorig_report.cpp)
target_include_directories(fc_autorig_report PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fc_autorig_report PRIVATE fc_autorig fc_synth fc_mesh fc_rig)

fc_add_gtest(fc_autorig_tests
  SOURCES auto_place_test.cpp
  LIBS fc_autorig fc_synth fc_mesh fc_rig)
# The auto-placed rig in the clone evaluation (needs core/clone).
if(TARGET fc_clone)
  fc_add_gtest(fc_autorig_clone_tests SOURCES auto_rig_clone_test.cpp LIBS fc_autorig fc_clone)
endif()

# The CLI end to end (needs the facecloner executable from app/).
if(TARGET facecloner)
  fc_add_gtest(fc_autorig_cli_tests SOURCES cli_auto_test.cpp LIBS fc_mesh)
  add_dependencies(fc_autorig_cli_tests facecloner)
  target_compile_definitions(fc_autorig_cli_tests PRIVATE FC_FACECLONER="$<TARGET_FILE:facecloner>")
endif()
