cmake_minimum_required(VERSION 3.20)
project(recoverdyn VERSION 0.1.0 LANGUAGES CXX)

# recoverdyn has two halves with a one-way data flow:
#   generator/ (GiNaC)  description -> symbolic model -> analysis / emitted code
#   runtime/   (Eigen)  runs the committed kernels in generated/, never needs GiNaC
# RECOVERDYN_WITH_GENERATOR=OFF builds the runtime and generated kernels alone. The layers and
# what each may include: the recoverdyn_layer() table below.
option(RECOVERDYN_WITH_GENERATOR "Build the GiNaC-based generator and the recoverdyn CLI" ON)
option(RECOVERDYN_BUILD_TESTS "Build the Catch2 test suite" ON)
# Robustness builds (scripts/setup_and_test.sh, scripts/fuzz.sh): each in its own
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

if(RECOVERDYN_WITH_GENERATOR)
  pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac)
  # URDF import (generator/description/urdf_reader.cpp): urdfdom, Debian liburdfdom-dev.
  pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
endif()
# Stiff integration: SUNDIALS CVODE BDF with the dense direct solver (libsundials-dev).
find_package(SUNDIALS 6 REQUIRED CONFIG)

# ---------------------------------------------------------------- layers
# One library per layer, lowest first. USES is the whole dependency table: each library links
# exactly the layers it uses, and the build fails on an #include of any other layer
# (recoverdyn_layer_check, cmake/CheckLayers.cmake; tests/layers shows it failing). The data
# flow: description -> model -> dynamics -> analysis / codegen -> generated/ -> runtime; the
# runtime is declared first because codegen and the robots build on its kernel table.
#
#   layer        directory              may include (besides itself)
#   support      support/               -            YAML field reading, InputError; no GiNaC
#   runtime      runtime/               support      Eigen/odeint/CVODE, never GiNaC
#   robots       generated/             runtime      the committed kernels and their tables
#   symbolic     generator/symbolic     -            expressions, coordinates, exact rotations
#   description  generator/description  symbolic support
#   model        generator/model        description symbolic
#   dynamics     generator/dynamics     model description symbolic
#   analysis     generator/analysis     dynamics description symbolic
#   codegen      generator/codegen      dynamics model description symbolic runtime
#                                       (it emits code against the runtime's kernel catalogue)
#   compile      generator/compile      codegen description support runtime: robots compiled at run time
#   cli          generator/cli          every layer  the `recoverdyn` executable
include(cmake/RecoverdynLayers.cmake)
recoverdyn_layer(support     DIRS support)
recoverdyn_layer(runtime     DIRS runtime               USES support)
# An object library: every robot's table is linked into each program that links the robots
# directly (programs do; objects do not pass on through a static library that uses them).
recoverdyn_layer(robots      DIRS generated             OBJECT USES runtime)
if(RECOVERDYN_SANITIZE OR RECOVERDYN_FUZZ)
  # AddressSanitizer only for the generated kernels: their straight-line functions of thousands
  # of statements (the free-floating arms' derivative kernels) take clang-14 over ten minutes each
  # with ASan and UBSan together, against 6 s with ASan alone. UBSan's checks have nothing to find
  # in double arithmetic on fixed-size arrays; ASan still checks every access they make.
  get_target_property(_robot_sources recoverdyn_robots SOURCES)
  set_source_files_properties(${_robot_sources} PROPERTIES COMPILE_OPTIONS "-fno-sanitize=undefined")
endif()
recoverdyn_layer(symbolic    DIRS generator/symbolic    GENERATOR)
recoverdyn_layer(description DIRS generator/description GENERATOR USES symbolic support)
recoverdyn_layer(model       DIRS generator/model       GENERATOR USES description symbolic)
recoverdyn_layer(dynamics    DIRS generator/dynamics    GENERATOR USES model description symbolic)
recoverdyn_layer(analysis    DIRS generator/analysis    GENERATOR USES dynamics description symbolic)
recoverdyn_layer(codegen     DIRS generator/codegen     GENERATOR USES dynamics model description symbolic runtime)
recoverdyn_layer(compile     DIRS generator/compile     GENERATOR USES codegen description support runtime)
# The sweep's MPI and no-MPI halves are excluded here and one is added below (RECOVERDYN_WITH_MPI).
recoverdyn_layer(cli         DIRS generator/cli         GENERATOR EXCLUDE "generator/cli/(main|sweep_mpi|sweep_mpi_off)\\.cpp$"
                 USES compile analysis codegen dynamics model description symbolic support robots runtime)
recoverdyn_layer_check()

target_link_libraries(recoverdyn_support PUBLIC yaml-cpp)
target_link_libraries(recoverdyn_runtime PUBLIC Eigen3::Eigen fmt::fmt Boost::boost ${CMAKE_DL_LIBS})
target_link_libraries(recoverdyn_runtime PRIVATE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
                      SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared)
if(RECOVERDYN_WITH_GENERATOR)
  target_link_libraries(recoverdyn_symbolic PUBLIC PkgConfig::GINAC)
  target_link_libraries(recoverdyn_description PUBLIC PkgConfig::URDFDOM fmt::fmt)
  target_link_libraries(recoverdyn_analysis PUBLIC fmt::fmt nlohmann_json::nlohmann_json)
  target_link_libraries(recoverdyn_codegen PUBLIC fmt::fmt Eigen3::Eigen)
  # -- Emitted support code: generator/codegen/support/*.inc as string constants (cmake/EmbedText.cmake).
  include(cmake/EmbedText.cmake)
  recoverdyn_embed_text(recoverdyn_codegen recoverdyn::codegen::support_text generator/codegen/support)
  # -- Robots compiled at run time (generator/compile): SHA-256 keys (OpenSSL), dlopen, and the
  # runtime headers a generated table adapter includes, embedded (cmake/EmbedFiles.cmake).
  find_package(OpenSSL REQUIRED)
  target_link_libraries(recoverdyn_compile PUBLIC OpenSSL::Crypto yaml-cpp fmt::fmt ${CMAKE_DL_LIBS})
  include(cmake/EmbedFiles.cmake)
  recoverdyn_embed_files(recoverdyn_compile embedded_runtime_headers
                         FILES runtime/model/kernel_table.hpp runtime/model/kernel_catalogue.def)
  target_link_libraries(recoverdyn_cli PUBLIC CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
  # `recoverdyn sweep` over MPI ranks (generator/cli/sweep_mpi.cpp): on where MPI is found. Off in
  # the sanitized builds: Open MPI's own allocations at MPI_Init are LeakSanitizer reports.
  find_package(MPI COMPONENTS CXX QUIET)
  include(CMakeDependentOption)
  cmake_dependent_option(RECOVERDYN_WITH_MPI "Distribute `recoverdyn sweep` over MPI ranks" ON
                         "MPI_CXX_FOUND;NOT RECOVERDYN_SANITIZE;NOT RECOVERDYN_FUZZ" OFF)
  if(RECOVERDYN_WITH_MPI)
    target_sources(recoverdyn_cli PRIVATE generator/cli/sweep_mpi.cpp)
    target_link_libraries(recoverdyn_cli PUBLIC MPI::MPI_CXX)
  else()
    target_sources(recoverdyn_cli PRIVATE generator/cli/sweep_mpi_off.cpp)
  endif()

  # Every generator layer at once, for tests, benchmarks and fuzz harnesses.
  add_library(recoverdyn_generator INTERFACE)
  target_link_libraries(recoverdyn_generator INTERFACE recoverdyn_cli)

  add_executable(recoverdyn generator/cli/main.cpp)
  target_link_libraries(recoverdyn PRIVATE recoverdyn_cli recoverdyn_robots)  # robots: their objects
  target_compile_options(recoverdyn PRIVATE ${RECOVERDYN_WARNINGS})
  set_target_properties(recoverdyn PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()

include(cmake/RecoverdynAddRobot.cmake OPTIONAL)

# ---------------------------------------------------------------- tests
# One Catch2 executable per folder of tests/ (tests/<area>/*.cpp -> recoverdyn_<area>_tests),
# each test case registered with ctest. Areas that need the generator are skipped without it.
# tests/peers adds the other engines' numbers to code paths the other areas already run; the
# sanitized pass of scripts/setup_and_test.sh leaves it out (the engines are not instrumented).
option(RECOVERDYN_BUILD_PEERS "Build the cross-validation tests against MuJoCo, DART and KDL (tests/peers)" ON)
if(RECOVERDYN_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 REQUIRED)
  include(Catch)
  add_library(recoverdyn_test_main OBJECT tests/main.cpp)
  target_link_libraries(recoverdyn_test_main PUBLIC Catch2::Catch2)
  # tests/support: generator-side test helpers (independent reference dynamics), compiled once
  # and linked into every generator test area that uses them.
  if(RECOVERDYN_WITH_GENERATOR)
    file(GLOB TEST_SUPPORT_SOURCES CONFIGURE_DEPENDS tests/support/*.cpp)
    add_library(recoverdyn_test_support STATIC ${TEST_SUPPORT_SOURCES})
    target_include_directories(recoverdyn_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(recoverdyn_test_support PUBLIC recoverdyn_generator)
    target_compile_options(recoverdyn_test_support PRIVATE ${RECOVERDYN_WARNINGS})
  endif()
  file(GLOB TEST_AREAS LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/tests ${CMAKE_CURRENT_SOURCE_DIR}/tests/*)
  foreach(area ${TEST_AREAS})
    if(NOT IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests/${area} OR area STREQUAL "data" OR area STREQUAL "support")
      continue()
    endif()
    if(area STREQUAL "peers" AND NOT RECOVERDYN_BUILD_PEERS)
      message(STATUS "peers: cross-validation against MuJoCo/DART/KDL not built (RECOVERDYN_BUILD_PEERS=OFF)")
      continue()
    endif()
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/${area}/CMakeLists.txt)
      add_subdirectory(tests/${area})   # areas with special dependencies (peers)
      continue()
    endif()
    if(NOT RECOVERDYN_WITH_GENERATOR AND NOT area STREQUAL "runtime")
      continue()
    endif()
    file(GLOB AREA_SOURCES CONFIGURE_DEPENDS tests/${area}/*.cpp)
    if(NOT AREA_SOURCES)
      continue()
    endif()
    set(target recoverdyn_${area}_tests)
    add_executable(${target} ${AREA_SOURCES} $<TARGET_OBJECTS:recoverdyn_test_main>)
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${target} PRIVATE Catch2::Catch2 recoverdyn_robots recoverdyn_runtime)
    # The runtime area must also build without GiNaC, so it does not use tests/support.
    if(RECOVERDYN_WITH_GENERATOR AND NOT area STREQUAL "runtime")
      target_link_libraries(${target} PRIVATE recoverdyn_test_support recoverdyn_generator)
    elseif(RECOVERDYN_WITH_GENERATOR)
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

# ---------------------------------------------------------------- Python module (docs/python.md)
# RECOVERDYN_BUILD_PYTHON (python/CMakeLists.txt): on where python3-dev, NumPy and pybind11 are found.
if(RECOVERDYN_WITH_GENERATOR)
  add_subdirectory(python)
endif()

# ---------------------------------------------------------------- benchmarks (bench/README.md)
include(CMakeDependentOption)
cmake_dependent_option(RECOVERDYN_BUILD_BENCH "Build the benchmarks in bench/ (Google Benchmark)" ON
                       "RECOVERDYN_WITH_GENERATOR" OFF)
if(RECOVERDYN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
