# GUI tests: the real main window in a real X window (run under xvfb-run), pixels read back
# from the VTK view's framebuffer.
function(fc_add_gui_test name)
  add_executable(${name} ${ARGN})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE fc_studio Qt6::Test)
  target_compile_definitions(${name} PRIVATE FC_TEST_DATA_DIR="${FC_TEST_DATA_DIR}")
  vtk_module_autoinit(TARGETS ${name} MODULES ${VTK_LIBRARIES})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS gui TIMEOUT 120
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;QT_XCB_GL_INTEGRATION=xcb_glx;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/config-${name};XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/data-${name}")
endfunction()

fc_add_gui_test(fc_studio_window_test studio_window_test.cpp gui_test_util.cpp)
fc_add_gui_test(fc_rig_authoring_test rig_authoring_test.cpp gui_test_util.cpp)
# Backups, autosave, recovery after a killed studio, big-mesh loading (docs/reliability.md).
fc_add_gui_test(fc_studio_reliability_test reliability_test.cpp gui_test_util.cpp)
set_tests_properties(fc_studio_reliability_test PROPERTIES TIMEOUT 300)
# A big mesh opens without freezing the GUI thread: longest heartbeat gap, preview, picking.
fc_add_gui_test(fc_big_mesh_test big_mesh_test.cpp gui_test_util.cpp)
set_tests_properties(fc_big_mesh_test PROPERTIES TIMEOUT 300)

# Not a test: writes the screenshots in docs/images (see the file's header).
add_executable(fc_docs_screenshots docs_screenshots.cpp)
target_include_directories(fc_docs_screenshots PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fc_docs_screenshots PRIVATE fc_studio Qt6::Test)
vtk_module_autoinit(TARGETS fc_docs_screenshots MODULES ${VTK_LIBRARIES})
fc_add_gui_test(fc_live_preview_test live_preview_test.cpp gui_test_util.cpp)
# The studio as a daily tool (issue 20): video pacing, shortcuts, markers, guidance, layout, files.
fc_add_gui_test(fc_studio_daily_test daily_tool_test.cpp gui_test_util.cpp)
set_tests_properties(fc_studio_daily_test PROPERTIES TIMEOUT 300)
# The take reader on its fuzz corpus and hand-written bad takes: Qt Core only, no window.
add_executable(fc_take_file_test take_file_test.cpp)
set_target_properties(fc_take_file_test PROPERTIES AUTOMOC ON)
target_include_directories(fc_take_file_test PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fc_take_file_test PRIVATE fc_studio Qt6::Test)
target_compile_definitions(fc_take_file_test PRIVATE FC_TAKE_CORPUS_DIR="${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/fuzz_take")
add_test(NAME fc_take_file_test COMMAND fc_take_file_test)
set_tests_properties(fc_take_file_test PROPERTIES TIMEOUT 60 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
# Auto-place in the Correspondences dock (issue 19): a document and its panel, no main window.
add_executable(fc_auto_place_control_test auto_place_control_test.cpp)
set_target_properties(fc_auto_place_control_test PROPERTIES AUTOMOC ON)
target_include_directories(fc_auto_place_control_test PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fc_auto_place_control_test PRIVATE fc_studio Qt6::Test)
vtk_module_autoinit(TARGETS fc_auto_place_control_test MODULES ${VTK_LIBRARIES})
add_test(NAME fc_auto_place_control_test COMMAND fc_auto_place_control_test)
set_tests_properties(fc_auto_place_control_test PROPERTIES LABELS gui TIMEOUT 120 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
# Takes out of the studio (issue 18): File ▸ Export Take As…, Live ▸ Stream to VMC Receiver.
fc_add_gui_test(fc_studio_take_export_test take_export_test.cpp gui_test_util.cpp)
target_link_libraries(fc_studio_take_export_test PRIVATE PkgConfig::LIBLO)
