# core/: the GUI-free library. No Qt Widgets, no VTK (checked by tests/deps).
# One static library per module, so a module and its tests build on their own.
# A module is a folder with a CMakeLists.txt; each one defines fc_<module>.
function(fc_core_module name)
  add_library(fc_${name} STATIC ${ARGN})
  target_include_directories(fc_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_features(fc_${name} PUBLIC cxx_std_17)
  target_compile_options(fc_${name} PRIVATE -Wall -Wextra)
  add_library(fc::${name} ALIAS fc_${name})
endfunction()

foreach(module ${FC_CORE_MODULES})
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt")
    add_subdirectory(${module})
  endif()
endforeach()
