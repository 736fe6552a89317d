# Whole-build checks: no Qt5 in any binary (Debian's VTK Qt module and OpenCV highgui
# would pull it in), and core/ stays free of Qt and VTK.
set(FC_DEP_CHECK_TARGETS facecloner)
foreach(t facecloner-studio fc_studio_window_test fc_rig_authoring_test fc_mesh_tests fc_rig_tests fc_detect_tests fc_track_tests
          fc_synth_tests fc_render_tests fc_clone_tests)
  if(TARGET ${t})
    list(APPEND FC_DEP_CHECK_TARGETS ${t})
  endif()
endforeach()
set(FC_DEP_CHECK_FILES "")
foreach(t ${FC_DEP_CHECK_TARGETS})
  list(APPEND FC_DEP_CHECK_FILES "$<TARGET_FILE:${t}>")
endforeach()
add_test(NAME deps.no_qt5_linked COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_no_qt5.sh ${FC_DEP_CHECK_FILES})
add_test(NAME deps.core_is_gui_free COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_core_gui_free.sh ${PROJECT_SOURCE_DIR}/core)
set_tests_properties(deps.no_qt5_linked deps.core_is_gui_free PROPERTIES LABELS deps)

if(TARGET Qt6::lupdate)
  add_test(NAME deps.korean_translation_complete
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_translations.sh $<TARGET_FILE:Qt6::lupdate>
            ${PROJECT_SOURCE_DIR}/translations/facecloner_ko.ts ${PROJECT_BINARY_DIR}/ui/studio/.lupdate/fc_studio_project.cmake
            ${CMAKE_COMMAND} ${Qt6LinguistTools_DIR}/GenerateLUpdateProject.cmake)
  set_tests_properties(deps.korean_translation_complete PROPERTIES LABELS deps)
endif()
