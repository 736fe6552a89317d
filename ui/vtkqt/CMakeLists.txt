# fc_vtkqt: the Qt6 ↔ VTK bridge (a QOpenGLWidget hosting vtkGenericOpenGLRenderWindow).
add_library(fc_vtkqt STATIC vtk_opengl_widget.cpp vtk_key_map.cpp)
set_target_properties(fc_vtkqt PROPERTIES AUTOMOC ON)
target_include_directories(fc_vtkqt PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fc_vtkqt PUBLIC Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets
  ${VTK_LIBRARIES})  # the components the top CMakeLists asks for; autoinit needs them all
vtk_module_autoinit(TARGETS fc_vtkqt MODULES ${VTK_LIBRARIES})
