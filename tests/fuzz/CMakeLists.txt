# libFuzzer targets (clang only): configure a separate tree with
#   CXX=clang++ cmake -S . -B build-fuzz -DSHOCKCHAIN_FUZZ=ON -DSHOCKCHAIN_TESTS=OFF
# and run tests/fuzz/run_fuzz.sh build-fuzz SECONDS.
foreach(t fuzz_scene fuzz_path fuzz_history_csv fuzz_contact_law fuzz_limb_kernels)
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE shockchain_lib shockchain_warnings)
  target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)  # tests/support
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
endforeach()
