# Face Cloner Studio — top-level build.
# C is enabled because Debian's VTK config pulls MPI::MPI_C (see docs/build-notes.md).
cmake_minimum_required(VERSION 3.24)
project(FaceClonerStudio VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

include(GNUInstallDirs)
# `cmake --install` and cpack install what is built, they never build everything first
# (scripts/package.sh builds the programs it packages).
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)

option(FC_BUILD_STUDIO "Build the Qt6 studio (needs Qt6 + VTK)" ON)
option(FC_BUILD_TESTS "Build the tests" ON)
option(FC_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(FC_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)

# The core modules, in dependency order. A developer may build a subset
# (-DFC_CORE_MODULES="mesh;pose") while another module is in progress.
set(FC_ALL_CORE_MODULES mesh pose features rig detect synth track clone autorig)
set(FC_CORE_MODULES "${FC_ALL_CORE_MODULES}" CACHE STRING "core/ modules to build")
# A build folder configured before autorig joined the list keeps its old full list in the
# cache: bring it up to date (a deliberate subset is left alone).
if(FC_CORE_MODULES STREQUAL "mesh;pose;features;rig;detect;synth;track;clone")
  set(FC_CORE_MODULES "${FC_ALL_CORE_MODULES}" CACHE STRING "core/ modules to build" FORCE)
endif()

# core/export (issue 18) joins the list here, after the cache is set: a cached list that holds
# every module but export was a full list from before, and is brought up to date.
list(APPEND FC_ALL_CORE_MODULES export)
set(FC_MISSING_CORE_MODULES "")
foreach(m ${FC_ALL_CORE_MODULES})
  if(NOT m IN_LIST FC_CORE_MODULES)
    list(APPEND FC_MISSING_CORE_MODULES ${m})
  endif()
endforeach()
if(FC_MISSING_CORE_MODULES STREQUAL "export")
  set(FC_CORE_MODULES "${FC_ALL_CORE_MODULES}" CACHE STRING "core/ modules to build" FORCE)
endif()

# Where the built-in assets live at run time when running from the build tree.
set(FC_RESOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/resources")

# --- Third-party packages (all from Debian 12) ------------------------------
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Only the OpenCV modules we use: never highgui (it links Qt5).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs video videoio calib3d objdetect features2d dnn)
find_package(OpenMesh REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

if(FC_BUILD_STUDIO)
  # Explicit components so VTK's Qt5 module (GUISupportQt) is never searched for.
  find_package(VTK 9.1 REQUIRED COMPONENTS
    CommonCore CommonDataModel CommonTransforms CommonExecutionModel
    RenderingCore RenderingOpenGL2 RenderingUI RenderingFreeType RenderingAnnotation
    InteractionStyle FiltersCore FiltersSources FiltersGeneral IOImage)
  find_package(Qt6 6.2 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Concurrent LinguistTools)
  if(FC_BUILD_TESTS)
    find_package(Qt6 6.2 REQUIRED COMPONENTS Test)
  endif()
endif()

add_subdirectory(core)
if(FC_BUILD_STUDIO)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
# Install rules, desktop entry, man pages, the .deb (docs/packaging.md).
add_subdirectory(packaging)

if(FC_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(FC_BUILD_FUZZERS AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_subdirectory(tests/fuzz)
endif()
if(FC_BUILD_BENCHMARKS AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt")
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
