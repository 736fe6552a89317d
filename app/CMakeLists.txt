# app/: the executables, thin layers over core/ (and ui/ for the studio).

# --- facecloner (CLI): every app/cli/cmd_*.cpp is a sub-command that registers itself.
file(GLOB FC_CLI_COMMAND_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/cmd_*.cpp)
# cmd_<module>.cpp and cmd_<module>_<more>.cpp are built only when that core module is (see
# FC_CORE_MODULES).
set(FC_CLI_COMMANDS "")
foreach(f ${FC_CLI_COMMAND_FILES})
  get_filename_component(n ${f} NAME_WE)
  string(REGEX REPLACE "^cmd_([a-z]+).*$" "\\1" n ${n})
  if(NOT n IN_LIST FC_ALL_CORE_MODULES OR TARGET fc_${n})
    list(APPEND FC_CLI_COMMANDS ${f})
  endif()
endforeach()
add_executable(facecloner cli/main.cpp cli/args.cpp ${FC_CLI_COMMANDS})
target_include_directories(facecloner PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(facecloner PRIVATE FC_VERSION="${PROJECT_VERSION}")
# Link every core module that exists (modules arrive one issue at a time).
foreach(module ${FC_CORE_MODULES})
  if(TARGET fc_${module})
    target_link_libraries(facecloner PRIVATE fc_${module})
  endif()
endforeach()
# Auto-placement of a new avatar's feature points (rig init without landmarks.json).
if(TARGET fc_autorig)
  target_compile_definitions(facecloner PRIVATE FC_HAVE_AUTORIG=1)
endif()
# `clone --vmc` streams through core/export when it is built.
if(TARGET fc_export)
  target_compile_definitions(facecloner PRIVATE FC_HAVE_EXPORT=1)
endif()
# Optional VTK-backed pieces (synthetic renderer) live in ui/ and are linked when built.
if(TARGET fc_render)
  target_link_libraries(facecloner PRIVATE fc_render)
  target_compile_definitions(facecloner PRIVATE FC_HAVE_RENDER=1)
  vtk_module_autoinit(TARGETS facecloner MODULES ${VTK_LIBRARIES})
endif()

# Guarded on the folder so the studio's CMakeLists can land after the rest of the tree.
if(FC_BUILD_STUDIO AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/studio/CMakeLists.txt")
  add_subdirectory(studio)
endif()
