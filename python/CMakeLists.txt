# The Python module `recoverdyn` (docs/python.md): a pybind11 extension recoverdyn._core over the
# runtime's RobotModel and the CLI's commands, plus the pure-Python package python/recoverdyn/.
# The build lays the package out in <build>/python/recoverdyn/ (the .py files copied, the
# extension beside them), so `PYTHONPATH=<build>/python` is all a user needs (README, Python).
#
# The interpreter: the Debian one by default (/usr/bin/python3, the one python3-numpy and
# pybind11-dev are for); a pyenv or venv python3 earlier in PATH usually has no NumPy.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy QUIET)
if(Python3_FOUND AND Python3_NumPy_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
set(recoverdyn_python_found OFF)
if(Python3_FOUND AND Python3_NumPy_FOUND AND pybind11_FOUND)
  set(recoverdyn_python_found ON)
endif()
# Off in the sanitized and fuzzing builds: an ASan-instrumented extension inside an
# uninstrumented python3 needs the sanitizer runtime LD_PRELOADed; the kernels it calls are the
# RobotModel ones the Catch2 tests already run under the sanitizers.
if(RECOVERDYN_SANITIZE OR RECOVERDYN_FUZZ)
  set(recoverdyn_python_found OFF)
endif()
option(RECOVERDYN_BUILD_PYTHON "Build the Python module recoverdyn (pybind11, NumPy)" ${recoverdyn_python_found})
if(NOT RECOVERDYN_BUILD_PYTHON)
  return()
endif()
if(NOT recoverdyn_python_found)
  message(WARNING "RECOVERDYN_BUILD_PYTHON: needs python3-dev, python3-numpy and pybind11-dev "
                  "(and no sanitizers); the Python module is not built")
  return()
endif()

# The extension is a shared object: the layers it links (the runtime and the committed robots)
# are position-independent code. The generator stays out of the module: analyze, derive,
# linearize, evaluate and the run-time compilation of a robot run the recoverdyn executable
# (docs/python.md), so its JSON is the module's data by construction.
foreach(layer support runtime robots)
  set_property(TARGET recoverdyn_${layer} PROPERTY POSITION_INDEPENDENT_CODE ON)
endforeach()

set(package_dir ${CMAKE_BINARY_DIR}/python/recoverdyn)
file(GLOB module_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pybind11_add_module(recoverdyn_python NO_EXTRAS ${module_sources})
target_link_libraries(recoverdyn_python PRIVATE recoverdyn_robots recoverdyn_runtime Python3::NumPy)
target_compile_definitions(recoverdyn_python PRIVATE RECOVERDYN_CLI_PATH="$<TARGET_FILE:recoverdyn>"
                           RECOVERDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(recoverdyn_python PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(recoverdyn_python PRIVATE ${RECOVERDYN_WARNINGS})
# One translation unit (a unity build of the files): the pybind11 headers dominate each file's
# compile time: 149 s as seven units against 54 s as one (wall, a loaded 2-core machine).
set_target_properties(recoverdyn_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${package_dir}
                      UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)

# The pure-Python part, copied next to the extension on every build.
file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/recoverdyn/*.py)
add_custom_target(recoverdyn_python_package ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory ${package_dir}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${package_files} ${package_dir}
  DEPENDS ${package_files}
  COMMENT "Python package recoverdyn -> ${package_dir}")
add_dependencies(recoverdyn_python recoverdyn_python_package recoverdyn)

# Tests (python/tests, pytest): run by ctest with the package on PYTHONPATH; the C++ reference
# (python/reference/kernel_values.cpp) makes the same RobotModel calls outside Python, for the
# bit-for-bit comparison.
if(RECOVERDYN_BUILD_TESTS)
  add_executable(recoverdyn_python_reference reference/kernel_values.cpp)
  target_link_libraries(recoverdyn_python_reference PRIVATE recoverdyn_robots recoverdyn_runtime)
  target_compile_options(recoverdyn_python_reference PRIVATE ${RECOVERDYN_WARNINGS})
  add_dependencies(recoverdyn_python recoverdyn_python_reference)
  add_test(NAME python:pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python:pytest PROPERTIES TIMEOUT 300 ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;RECOVERDYN_CLI=$<TARGET_FILE:recoverdyn>;RECOVERDYN_REFERENCE=$<TARGET_FILE:recoverdyn_python_reference>;RECOVERDYN_CACHE_DIR=${CMAKE_BINARY_DIR}/python/test-cache;PYTHONDONTWRITEBYTECODE=1")
endif()
