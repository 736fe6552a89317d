# tests/install: what `cmake --install` puts in a prefix works with the source and build
# trees out of reach (docs/packaging.md), and the generated bash completion completes.
set(FC_INSTALL_TEST_ARGS ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
if(TARGET facecloner-studio)
  add_executable(fc_screen_grab screen_grab.cpp ${PROJECT_SOURCE_DIR}/tests/ui/gui_test_util.cpp)
  target_include_directories(fc_screen_grab PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fc_screen_grab PRIVATE Qt6::Widgets Qt6::Test)
  list(APPEND FC_INSTALL_TEST_ARGS $<TARGET_FILE:fc_screen_grab>)
endif()
# They run the commands a subset build (FC_CORE_MODULES) may lack: rig init, and for the
# completion rig, detect, track, clone, evaluate-pose.
if(TARGET fc_rig)
  add_test(NAME install.prefix COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_install.sh ${FC_INSTALL_TEST_ARGS})
  set_tests_properties(install.prefix PROPERTIES LABELS install TIMEOUT 180
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;QT_XCB_GL_INTEGRATION=xcb_glx")
endif()
if(TARGET fc_rig AND TARGET fc_detect AND TARGET fc_track AND TARGET fc_clone)
  add_test(NAME install.bash_completion
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_completion.sh ${PROJECT_BINARY_DIR}/packaging/completion/facecloner)
  set_tests_properties(install.bash_completion PROPERTIES LABELS install TIMEOUT 60)
endif()
