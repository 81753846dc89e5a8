# Code generation tests: the committed generated kernels against the symbolic model,
# the paper 1 controller kernels, byte-for-byte regeneration through the CLI, strict-warning
# compilation of the emitted code with g++ and clang++, and the examples/ application built
# through recoverdyn_add_robot in a scratch directory.
if(NOT RECOVERDYN_WITH_GENERATOR)
  return()
endif()

file(GLOB CODEGEN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(recoverdyn_codegen_tests ${CODEGEN_TEST_SOURCES} $<TARGET_OBJECTS:recoverdyn_test_main>)
target_include_directories(recoverdyn_codegen_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(recoverdyn_codegen_tests PRIVATE Catch2::Catch2 recoverdyn_test_support recoverdyn_generator recoverdyn_robots recoverdyn_runtime)
target_compile_definitions(recoverdyn_codegen_tests PRIVATE
  RECOVERDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RECOVERDYN_BINARY_DIR="${CMAKE_BINARY_DIR}")
target_compile_options(recoverdyn_codegen_tests PRIVATE ${RECOVERDYN_WARNINGS})
add_dependencies(recoverdyn_codegen_tests recoverdyn)  # the regeneration test runs the CLI
catch_discover_tests(recoverdyn_codegen_tests TEST_PREFIX "codegen:" PROPERTIES TIMEOUT 600)

# The emitted code compiles cleanly with -Wall -Wextra -Werror -pedantic (header, kernels,
# Eigen overloads) under every available compiler. The small paper robots keep this fast.
set(_strict_robots pd1991_fixed_2link pd1991_free_floating np2015_flexible_planar pd1991_decoupled_axis)
find_program(RECOVERDYN_CLANGXX NAMES clang++ clang++-14)
set(_compilers ${CMAKE_CXX_COMPILER})
if(RECOVERDYN_CLANGXX)
  list(APPEND _compilers ${RECOVERDYN_CLANGXX})
endif()
foreach(_compiler ${_compilers})
  get_filename_component(_compiler_name ${_compiler} NAME)
  foreach(_robot ${_strict_robots})
    set(_dir ${PROJECT_SOURCE_DIR}/generated/${_robot})
    add_test(NAME "codegen:strict warnings ${_compiler_name} ${_robot}"
             COMMAND sh -c "'${_compiler}' -std=c++17 -O2 -Wall -Wextra -Werror -pedantic -fsyntax-only '${_dir}/${_robot}.cpp' && printf '#include <Eigen/Core>\\n#include \"${_robot}_eigen.hpp\"\\nint main() { return 0; }\\n' | '${_compiler}' -std=c++17 -Wall -Wextra -Werror -pedantic -fsyntax-only -I'${_dir}' -I'${EIGEN3_INCLUDE_DIR}' -x c++ -")
  endforeach()
endforeach()

# examples/ configured and built as its own project through recoverdyn_add_robot, then run.
set(_example_build ${CMAKE_BINARY_DIR}/codegen_example_build)
add_test(NAME "codegen:example application builds and runs"
         COMMAND sh -c "rm -rf '${_example_build}' && '${CMAKE_COMMAND}' -S '${PROJECT_SOURCE_DIR}/examples' -B '${_example_build}' -DCMAKE_BUILD_TYPE=Release -DRECOVERDYN_EXECUTABLE=$<TARGET_FILE:recoverdyn> > '${_example_build}.log' 2>&1 && '${CMAKE_COMMAND}' --build '${_example_build}' -j 2 >> '${_example_build}.log' 2>&1 && '${_example_build}/recovery_example'")
set_tests_properties("codegen:example application builds and runs" PROPERTIES TIMEOUT 300)
