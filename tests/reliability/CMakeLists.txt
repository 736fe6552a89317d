# tests/reliability: bad input of every kind for the mesh loaders and the rig reader, each
# refused with a typed error (never a crash), plus a replay of the fuzzers' corpora so every
# input a fuzzer ever found stays a regression test in the ordinary (gcc) build.
if(TARGET fc_rig)
  fc_add_gtest(fc_reliability_tests
    SOURCES
      mesh_bad_input_test.cpp
      mesh_topology_test.cpp
      mesh_size_test.cpp
      rig_bad_input_test.cpp
      corpus_replay_test.cpp
      mesh_om_chunks_test.cpp
    LIBS fc_rig)
  target_compile_definitions(fc_reliability_tests PRIVATE
    FC_FUZZ_CORPUS_DIR="${PROJECT_SOURCE_DIR}/tests/fuzz/corpus")
endif()
