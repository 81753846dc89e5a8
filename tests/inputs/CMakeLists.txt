# tests/inputs: URDF / DH / overlay readers and fault handling. Like the generic test
# areas, plus the reader entry points shared with the libFuzzer harnesses (fuzz/) and the
# hand-written kernels of tests/runtime, so that scenarios replay without generated code.
if(NOT RECOVERDYN_WITH_GENERATOR)
  return()
endif()
set(target recoverdyn_inputs_tests)
file(GLOB INPUTS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(${target} ${INPUTS_TEST_SOURCES}
  ${PROJECT_SOURCE_DIR}/fuzz/reader_entry_points.cpp
  ${PROJECT_SOURCE_DIR}/tests/runtime/hand_kernels.cpp
  $<TARGET_OBJECTS:recoverdyn_test_main>)
target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(${target} PRIVATE Catch2::Catch2 recoverdyn_generator recoverdyn_robots recoverdyn_runtime)
target_compile_definitions(${target} PRIVATE
  RECOVERDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RECOVERDYN_BINARY_DIR="${CMAKE_BINARY_DIR}")
target_compile_options(${target} PRIVATE ${RECOVERDYN_WARNINGS})
add_dependencies(${target} recoverdyn)  # the CLI tests run the binary
catch_discover_tests(${target} TEST_PREFIX "inputs:" PROPERTIES TIMEOUT 600)
