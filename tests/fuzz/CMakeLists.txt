# tests/fuzz: libFuzzer targets for the mesh loaders, the rig JSON reader and exported
# configurations, clone progress manifests, takes, video containers and the take exports
# (.glb, PC2) read back, with their
# seed corpora in corpus/<target>/. Included from the top level only with
# FC_BUILD_FUZZERS=ON and clang. Run one with e.g.
#   build-fuzz/tests/fuzz/fuzz_rig_json -max_total_time=60 tests/fuzz/corpus/fuzz_rig_json
# (scripts/ci-sanitizers.sh does a short bounded run of every target).
#
# libFuzzer steers by coverage, so the code under test (not only the harness) must carry
# the coverage hooks: the core libraries the targets reach get -fsanitize=fuzzer-no-link.
# Those hooks need a sanitizer runtime at link time, so the same libraries also carry
# ASan + UBSan and pass them on to everything that links them (tests and CLI included):
# a fuzzing build is always a sanitizer build.
set(FC_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-omit-frame-pointer)
set(FC_FUZZ_CORPUS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/corpus" CACHE INTERNAL "seed corpora of tests/fuzz")

foreach(lib fc_mesh fc_features fc_rig fc_clone)
  if(TARGET ${lib})
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link ${FC_FUZZ_SANITIZERS})
    target_link_options(${lib} INTERFACE ${FC_FUZZ_SANITIZERS})
  endif()
endforeach()

# fc_add_fuzzer(<name> SOURCES ... LIBS ... [DEFINITIONS ...])
function(fc_add_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS;DEFINITIONS" ${ARGN})
  add_executable(${name} ${F_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${F_LIBS})
  target_compile_definitions(${name} PRIVATE ${F_DEFINITIONS})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${FC_FUZZ_SANITIZERS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer ${FC_FUZZ_SANITIZERS})
endfunction()

if(TARGET fc_mesh)
  foreach(format obj ply off stl om)
    fc_add_fuzzer(fuzz_mesh_${format} SOURCES fuzz_mesh_loader.cpp LIBS fc_mesh
                  DEFINITIONS FC_FUZZ_MESH_EXT=".${format}")
  endforeach()
endif()
if(TARGET fc_rig)
  fc_add_fuzzer(fuzz_rig_json SOURCES fuzz_rig_json.cpp LIBS fc_rig)
  fc_add_fuzzer(fuzz_configuration SOURCES fuzz_configuration.cpp LIBS fc_rig)
endif()
# The clone run's manifest and the video-file source (one binary per container: the
# container is read from the bytes, but FFmpeg's probe also weighs the extension).
if(TARGET fc_clone)
  fc_add_fuzzer(fuzz_clone_progress SOURCES fuzz_clone_progress.cpp LIBS fc_clone)
  foreach(container avi mp4 mkv)
    fc_add_fuzzer(fuzz_video_${container} SOURCES fuzz_video_source.cpp LIBS fc_clone
                  DEFINITIONS FC_FUZZ_VIDEO_EXT=".${container}")
  endforeach()
  add_executable(fuzz_make_video_seeds make_video_seeds.cpp)
  target_link_libraries(fuzz_make_video_seeds PRIVATE opencv_core opencv_imgproc opencv_videoio)
  # The studio's take reader needs Qt Core only; built without the studio, from its source.
  find_package(Qt6 QUIET COMPONENTS Core)
  if(Qt6Core_FOUND)
    fc_add_fuzzer(fuzz_take SOURCES fuzz_take.cpp ${PROJECT_SOURCE_DIR}/ui/studio/take.cpp LIBS fc_clone fc_export Qt6::Core)
  endif()
endif()

# The take exports read back as tests/export reads them (issue 21): the .glb through tinygltf,
# whose implementation (and its stb_image) is compiled into the target so that the fuzzer sees
# its coverage and the sanitizers its memory (Debian's libtinygltf.so, which the tests link, is
# the same 2.7 source without either; its headers need libstb-dev's stb_image.h), and PC2
# through tests/export/pc2_reader.h. Seeds: real exports of short takes (make_export_seeds.cpp).
fc_add_fuzzer(fuzz_pc2 SOURCES fuzz_pc2.cpp)
find_path(FC_STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb)
if(FC_STB_INCLUDE_DIR AND EXISTS /usr/include/tiny_gltf.h)
  fc_add_fuzzer(fuzz_glb SOURCES fuzz_glb.cpp LIBS nlohmann_json::nlohmann_json)
  target_include_directories(fuzz_glb PRIVATE ${FC_STB_INCLUDE_DIR})
else()
  message(STATUS "tests/fuzz: no stb_image.h (Debian libstb-dev) or tiny_gltf.h: fuzz_glb not built")
endif()
if(TARGET fc_export)
  add_executable(fuzz_make_export_seeds make_export_seeds.cpp)
  target_include_directories(fuzz_make_export_seeds PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fuzz_make_export_seeds PRIVATE fc_export)
endif()

# Regenerates the binary mesh seeds and the valid rig seeds (see make_seeds.cpp); not a test.
if(TARGET fc_rig)
  add_executable(fuzz_make_seeds make_seeds.cpp)
  target_include_directories(fuzz_make_seeds PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fuzz_make_seeds PRIVATE fc_rig)
endif()
