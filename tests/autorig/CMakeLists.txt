# The auto-placement report (figures for docs/autorig.md; parameters chosen on training faces).
add_executable(fc_autorig_report autorig_report.cpp)
target_include_directories(fc_autorig_report PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fc_autorig_report PRIVATE fc_autorig fc_synth fc_mesh fc_rig)
