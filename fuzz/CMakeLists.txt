# libFuzzer harnesses for the input readers. Configure a separate build with clang:
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++-14 -DRECOVERDYN_FUZZ=ON \
#         -DRECOVERDYN_BUILD_TESTS=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo
# RECOVERDYN_FUZZ instruments the whole build (coverage + ASan + UBSan, see the top-level
# CMakeLists.txt); scripts/fuzz.sh runs each harness for a bounded time on its corpus in
# tests/data/fuzz/. The same readers replay the corpus in the normal ctest
# (tests/inputs/fault_handling_test.cpp).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "RECOVERDYN_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
endif()
if(NOT RECOVERDYN_WITH_GENERATOR)
  message(FATAL_ERROR "RECOVERDYN_FUZZ needs the generator (the description readers)")
endif()
add_library(recoverdyn_fuzz_entry_points STATIC
  ${CMAKE_CURRENT_SOURCE_DIR}/reader_entry_points.cpp
  ${PROJECT_SOURCE_DIR}/tests/runtime/hand_kernels.cpp)
target_include_directories(recoverdyn_fuzz_entry_points PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(recoverdyn_fuzz_entry_points PUBLIC recoverdyn_generator recoverdyn_robots recoverdyn_runtime)
foreach(reader description urdf scenario)
  add_executable(${reader}_fuzzer ${CMAKE_CURRENT_SOURCE_DIR}/${reader}_fuzzer.cpp)
  target_link_libraries(${reader}_fuzzer PRIVATE recoverdyn_fuzz_entry_points recoverdyn_robots)
  target_compile_definitions(${reader}_fuzzer PRIVATE RECOVERDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(${reader}_fuzzer PRIVATE -fsanitize=fuzzer)
  target_link_options(${reader}_fuzzer PRIVATE -fsanitize=fuzzer)
  set_target_properties(${reader}_fuzzer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endforeach()
