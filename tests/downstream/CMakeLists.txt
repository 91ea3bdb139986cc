# A downstream project that uses an installed shockchain as the oracle of its own contact law.
# Configure it against an install prefix P:
#   cmake -S tests/downstream -B build-ds -DCMAKE_PREFIX_PATH=P && cmake --build build-ds && build-ds/oracle_test
# (docs/library.md includes this file; tests/downstream/run_downstream.sh runs it from ctest.)
cmake_minimum_required(VERSION 3.25)
project(shockchain_downstream LANGUAGES CXX)

find_package(shockchain CONFIG REQUIRED)

add_executable(oracle_test oracle_test.cpp)
target_link_libraries(oracle_test PRIVATE shockchain::shockchain)

# The scene layer (TOML scene files, scene_law()): a static library with toml++ as its link dependency.
add_executable(scene_test scene_test.cpp)
target_link_libraries(scene_test PRIVATE shockchain::scene)

enable_testing()
add_test(NAME oracle_test COMMAND oracle_test)
add_test(NAME scene_test COMMAND scene_test)
