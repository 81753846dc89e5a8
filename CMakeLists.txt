cmake_minimum_required(VERSION 3.20)
project(recoverdyn VERSION 0.1.0 LANGUAGES CXX)

# recoverdyn has two halves with a one-way data flow:
#   generator/ (GiNaC)  description -> symbolic model -> analysis / emitted code
#   runtime/   (Eigen)  links the committed kernels in generated/, never needs GiNaC
# RECOVERDYN_WITH_GENERATOR=OFF builds the runtime and generated kernels alone.
option(RECOVERDYN_WITH_GENERATOR "Build the GiNaC-based generator and the recoverdyn CLI" ON)
option(RECOVERDYN_BUILD_TESTS "Build the Catch2 test suite" ON)
# Robustness builds (issue 8; scripts/setup_and_test.sh, scripts/fuzz.sh): each in its own
# build directory. RECOVERDYN_FUZZ needs clang and builds the libFuzzer harnesses of fuzz/.
option(RECOVERDYN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (any report aborts)" OFF)
option(RECOVERDYN_FUZZ "Build the libFuzzer harnesses in fuzz/ (clang; implies the sanitizers)" OFF)
if(RECOVERDYN_SANITIZE OR RECOVERDYN_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(RECOVERDYN_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Boost REQUIRED)

set(RECOVERDYN_WARNINGS -Wall -Wextra -Werror)

# ---------------------------------------------------------------- generator
if(RECOVERDYN_WITH_GENERATOR)
  pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac)
  file(GLOB_RECURSE GENERATOR_SOURCES CONFIGURE_DEPENDS generator/*.cpp)
  list(FILTER GENERATOR_SOURCES EXCLUDE REGEX "generator/cli/main\\.cpp$")
  add_library(recoverdyn_generator STATIC ${GENERATOR_SOURCES})
  target_include_directories(recoverdyn_generator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(recoverdyn_generator PUBLIC PkgConfig::GINAC yaml-cpp fmt::fmt
                        nlohmann_json::nlohmann_json Eigen3::Eigen)
  target_compile_options(recoverdyn_generator PRIVATE ${RECOVERDYN_WARNINGS})
  # URDF import (generator/description/urdf_reader.cpp): urdfdom, Debian liburdfdom-dev.
  pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
  target_link_libraries(recoverdyn_generator PUBLIC PkgConfig::URDFDOM)

  add_executable(recoverdyn generator/cli/main.cpp)
  target_link_libraries(recoverdyn PRIVATE recoverdyn_generator recoverdyn_runtime CLI11::CLI11)
  target_compile_options(recoverdyn PRIVATE ${RECOVERDYN_WARNINGS})
  set_target_properties(recoverdyn PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()

# ---------------------------------------------------------------- runtime
file(GLOB_RECURSE RUNTIME_SOURCES CONFIGURE_DEPENDS runtime/*.cpp)
file(GLOB_RECURSE GENERATED_SOURCES CONFIGURE_DEPENDS generated/*.cpp)
add_library(recoverdyn_runtime STATIC ${RUNTIME_SOURCES} ${GENERATED_SOURCES})
target_include_directories(recoverdyn_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(recoverdyn_runtime PUBLIC Eigen3::Eigen fmt::fmt yaml-cpp Boost::boost)
# Stiff integration (issue 6): SUNDIALS CVODE BDF with the dense direct solver (libsundials-dev).
find_package(SUNDIALS 6 REQUIRED CONFIG)
target_link_libraries(recoverdyn_runtime PRIVATE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
                      SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared)
target_compile_options(recoverdyn_runtime PRIVATE ${RECOVERDYN_WARNINGS})

include(cmake/RecoverdynAddRobot.cmake OPTIONAL)

# ---------------------------------------------------------------- tests
# One Catch2 executable per folder of tests/ (tests/<area>/*.cpp -> recoverdyn_<area>_tests),
# each test case registered with ctest. Areas that need the generator are skipped without it.
if(RECOVERDYN_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 REQUIRED)
  include(Catch)
  add_library(recoverdyn_test_main OBJECT tests/main.cpp)
  target_link_libraries(recoverdyn_test_main PUBLIC Catch2::Catch2)
  file(GLOB TEST_AREAS LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/tests ${CMAKE_CURRENT_SOURCE_DIR}/tests/*)
  foreach(area ${TEST_AREAS})
    if(NOT IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests/${area} OR area STREQUAL "data" OR area STREQUAL "support")
      continue()
    endif()
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/${area}/CMakeLists.txt)
      add_subdirectory(tests/${area})   # areas with special dependencies (peers)
      continue()
    endif()
    if(NOT RECOVERDYN_WITH_GENERATOR AND NOT area STREQUAL "runtime")
      continue()
    endif()
    # tests/support holds generator-side test helpers (independent reference dynamics); the runtime
    # area must build without GiNaC, so it does not get them.
    if(area STREQUAL "runtime")
      file(GLOB AREA_SOURCES CONFIGURE_DEPENDS tests/${area}/*.cpp)
    else()
      file(GLOB AREA_SOURCES CONFIGURE_DEPENDS tests/${area}/*.cpp tests/support/*.cpp)
    endif()
    if(NOT AREA_SOURCES)
      continue()
    endif()
    set(target recoverdyn_${area}_tests)
    add_executable(${target} ${AREA_SOURCES} $<TARGET_OBJECTS:recoverdyn_test_main>)
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${target} PRIVATE Catch2::Catch2 recoverdyn_runtime)
    if(RECOVERDYN_WITH_GENERATOR)
      target_link_libraries(${target} PRIVATE recoverdyn_generator)
    endif()
    target_compile_definitions(${target} PRIVATE
      RECOVERDYN_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
      RECOVERDYN_BINARY_DIR="${CMAKE_BINARY_DIR}")
    target_compile_options(${target} PRIVATE ${RECOVERDYN_WARNINGS})
    catch_discover_tests(${target} TEST_PREFIX "${area}:" PROPERTIES TIMEOUT 600)
  endforeach()
endif()

if(RECOVERDYN_FUZZ)
  add_subdirectory(fuzz)
endif()

# ---------------------------------------------------------------- benchmarks (bench/README.md)
include(CMakeDependentOption)
cmake_dependent_option(RECOVERDYN_BUILD_BENCH "Build the benchmarks in bench/ (Google Benchmark)" ON
                       "RECOVERDYN_WITH_GENERATOR" OFF)
if(RECOVERDYN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
