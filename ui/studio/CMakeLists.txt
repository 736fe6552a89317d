# fc_studio: the studio's windows, views and documents (Qt6 Widgets + VTK through fc_vtkqt).
add_library(fc_studio STATIC
  main_window.cpp
  avatar_view.cpp
  avatar_polydata.cpp
  recent_files.cpp
  language.cpp
  rig_document.cpp
  rig_view.cpp
  rig_workspace.cpp
  cluster_colours.cpp
  correspondence_panel.cpp
  auto_place_control.cpp
  cluster_panel.cpp
  width_panel.cpp
  take.cpp
  take_export_actions.cpp
  live_session.cpp
  live_source_view.cpp
  live_panel.cpp
  live_workspace.cpp
  file_backup.cpp
  autosave_store.cpp
  rig_autosave.cpp
  recovery_dialog.cpp
  avatar_loader.cpp
  display_proxy.cpp
  paced_file_source.cpp
  studio_files.cpp
  shortcuts_dialog.cpp
  width_reach.cpp)
set_target_properties(fc_studio PROPERTIES AUTOMOC ON)
target_include_directories(fc_studio PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(fc_studio PRIVATE FC_VERSION="${PROJECT_VERSION}")
target_link_libraries(fc_studio PUBLIC fc_vtkqt fc_mesh fc_rig fc_autorig fc_features fc_clone fc_export fc_render Qt6::Widgets Qt6::Concurrent
  VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingAnnotation VTK::IOImage VTK::FiltersCore)
vtk_module_autoinit(TARGETS fc_studio MODULES ${VTK_LIBRARIES})

# Translations: lrelease at every build (embedded as :/i18n/facecloner_<lang>.qm);
# `cmake --build <dir> --target update_translations` runs lupdate over the UI sources.
qt_add_translations(fc_studio
  TS_FILES ${PROJECT_SOURCE_DIR}/translations/facecloner_en.ts ${PROJECT_SOURCE_DIR}/translations/facecloner_ko.ts
  RESOURCE_PREFIX /i18n
  LUPDATE_OPTIONS -no-obsolete -locations none)
