# ui/: everything that touches VTK or Qt Widgets, kept out of core/.
#   ui/render  fc_render  VTK-only (no Qt): offscreen synthetic ground-truth renderer
#   ui/vtkqt   fc_vtkqt   the small Qt6 QOpenGLWidget bridge hosting a VTK render window
#   ui/studio  fc_studio  the studio's windows, panels and documents
foreach(module render vtkqt studio)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt")
    add_subdirectory(${module})
  endif()
endforeach()
