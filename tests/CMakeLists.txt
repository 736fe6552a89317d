# tests/: one folder per module, GoogleTest under CTest (gtest_discover_tests), plus
# GUI tests under Xvfb (tests/ui) and whole-build checks (tests/deps).
set(FC_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

# fc_add_gtest(<name> SOURCES ... LIBS ...): a GoogleTest executable with each TEST a ctest case.
function(fc_add_gtest name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    FC_TEST_DATA_DIR="${FC_TEST_DATA_DIR}" FC_SOURCE_RESOURCE_DIR="${FC_RESOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${name}")
endfunction()

# render/ and ui/ test fc_render and the studio, which exist only with FC_BUILD_STUDIO.
# deps/ comes after ui/: it checks the binaries the folders before it defined.
if(FC_BUILD_STUDIO)
  set(FC_TEST_DIRS ${FC_CORE_MODULES} render cli ui deps reliability install)
else()
  set(FC_TEST_DIRS ${FC_CORE_MODULES} cli deps reliability install)
endif()
foreach(module ${FC_TEST_DIRS})
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt" AND (TARGET fc_${module} OR NOT module IN_LIST FC_ALL_CORE_MODULES))
    add_subdirectory(${module})
  endif()
endforeach()
