# Fuzz targets (tests/fuzz/fuzz_*.cpp, each an LLVMFuzzerTestOneInput()).
# - With SHOCKCHAIN_FUZZ=ON (clang; a tree of its own, see tests/run.sh --full): libFuzzer executables,
#   run by tests/fuzz/run_fuzz.sh for a bounded time with fresh seeds.
# - With SHOCKCHAIN_TESTS=ON (the default build): <target>_replay, the same target linked with
#   replay_main.cpp, and a ctest test that replays the committed corpus tests/fuzz/corpus/<target>/ and the
#   crash regressions tests/fuzz/regressions/<target>/ (label fuzz; deterministic, the quick tier).
set(SHOCKCHAIN_FUZZ_TARGETS fuzz_scene fuzz_path fuzz_history_csv fuzz_contact_law)
foreach(t IN LISTS SHOCKCHAIN_FUZZ_TARGETS)
  if(SHOCKCHAIN_FUZZ)
    add_executable(${t} ${t}.cpp)
    target_link_libraries(${t} PRIVATE shockchain_lib shockchain_warnings)
    target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)  # tests/support
    target_link_options(${t} PRIVATE -fsanitize=fuzzer)
  endif()
  if(SHOCKCHAIN_TESTS)
    add_executable(${t}_replay ${t}.cpp replay_main.cpp)
    target_link_libraries(${t}_replay PRIVATE shockchain_lib shockchain_warnings)
    target_include_directories(${t}_replay PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
    set(_inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t})
      list(APPEND _inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t})
    endif()
    add_test(NAME "fuzz replay: ${t}" COMMAND ${t}_replay ${_inputs})
    set_tests_properties("fuzz replay: ${t}" PROPERTIES LABELS "fuzz")
  endif()
endforeach()
if(SHOCKCHAIN_FUZZ)
  add_custom_target(shockchain_fuzzers DEPENDS ${SHOCKCHAIN_FUZZ_TARGETS})
endif()
if(SHOCKCHAIN_TESTS)
  list(TRANSFORM SHOCKCHAIN_FUZZ_TARGETS APPEND _replay OUTPUT_VARIABLE _replays)
  add_custom_target(shockchain_fuzz_replays DEPENDS ${_replays})
endif()
