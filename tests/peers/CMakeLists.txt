# Cross-validation of recoverdyn's dynamics against independent engines: MuJoCo, DART
# and KDL models are built in code from the same robot descriptions and compared at random
# states. A peer that is not installed is reported, never silently dropped: a configure-time
# warning, a ctest entry that shows as "Skipped", and a Catch2 test case that WARNs "SKIPPED".
if(NOT RECOVERDYN_WITH_GENERATOR)
  message(STATUS "peers: cross-validation needs the generator (RECOVERDYN_WITH_GENERATOR=OFF); not built")
  return()
endif()

option(RECOVERDYN_PEERS_MUJOCO "Cross-validate against MuJoCo when it is installed" ON)
option(RECOVERDYN_PEERS_DART "Cross-validate against DART when it is installed" ON)
option(RECOVERDYN_PEERS_KDL "Cross-validate against Orocos KDL when it is installed" ON)

set(target recoverdyn_peers_tests)
set(dir ${CMAKE_CURRENT_SOURCE_DIR})
add_executable(${target}
  ${dir}/test_harness.cpp ${dir}/test_mujoco.cpp ${dir}/test_dart.cpp ${dir}/test_kdl.cpp ${dir}/test_urdf_arms.cpp
  ${dir}/support/peer_robot.cpp ${dir}/support/reference_robot.cpp ${dir}/support/agreement.cpp
  ${dir}/support/check_agreement.cpp
  $<TARGET_OBJECTS:recoverdyn_test_main>)
target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(${target} PRIVATE Catch2::Catch2 recoverdyn_generator recoverdyn_robots recoverdyn_runtime fmt::fmt Eigen3::Eigen)
target_compile_definitions(${target} PRIVATE
  RECOVERDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RECOVERDYN_BINARY_DIR="${CMAKE_BINARY_DIR}")
target_compile_options(${target} PRIVATE ${RECOVERDYN_WARNINGS})

# Debian's DART and KDL are built for 16-byte Eigen alignment; with -march=native on AVX-512
# machines Eigen objects passed across their ABI would be misaligned.
if(CMAKE_CXX_FLAGS MATCHES "-march=native")
  target_compile_definitions(${target} PRIVATE EIGEN_MAX_ALIGN_BYTES=16 EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

set(missing_peers)
macro(recoverdyn_missing_peer peer package)
  message(WARNING "peers: ${peer} not found (install ${package}); its cross-validation tests are SKIPPED")
  list(APPEND missing_peers ${peer})
  add_test(NAME "peers:SKIPPED ${peer} not found"
           COMMAND ${CMAKE_COMMAND} -DPEER=${peer} -DPACKAGE=${package} -P ${dir}/report_missing_peer.cmake)
  set_tests_properties("peers:SKIPPED ${peer} not found" PROPERTIES SKIP_RETURN_CODE 1)
endmacro()

# MuJoCo: the mujoco::mujoco CMake target points at a qhull include directory Debian does not
# ship, so the library is linked directly.
find_library(RECOVERDYN_MUJOCO_LIBRARY NAMES mujoco)
find_path(RECOVERDYN_MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
if(RECOVERDYN_PEERS_MUJOCO AND RECOVERDYN_MUJOCO_LIBRARY AND RECOVERDYN_MUJOCO_INCLUDE_DIR)
  target_sources(${target} PRIVATE ${dir}/support/mujoco_peer.cpp)
  target_include_directories(${target} SYSTEM PRIVATE ${RECOVERDYN_MUJOCO_INCLUDE_DIR})
  target_link_libraries(${target} PRIVATE ${RECOVERDYN_MUJOCO_LIBRARY})
  target_compile_definitions(${target} PRIVATE RECOVERDYN_HAVE_MUJOCO=1)
else()
  recoverdyn_missing_peer(MuJoCo libmujoco-dev)
endif()

# DART: only the individual dynamics headers are used (dart/dart.hpp does not compile).
find_library(RECOVERDYN_DART_LIBRARY NAMES dart)
find_path(RECOVERDYN_DART_INCLUDE_DIR dart/dynamics/Skeleton.hpp)
if(RECOVERDYN_PEERS_DART AND RECOVERDYN_DART_LIBRARY AND RECOVERDYN_DART_INCLUDE_DIR)
  target_sources(${target} PRIVATE ${dir}/support/dart_peer.cpp)
  target_include_directories(${target} SYSTEM PRIVATE ${RECOVERDYN_DART_INCLUDE_DIR})
  target_link_libraries(${target} PRIVATE ${RECOVERDYN_DART_LIBRARY})
  target_compile_definitions(${target} PRIVATE RECOVERDYN_HAVE_DART=1)
else()
  recoverdyn_missing_peer(DART libdart-dev)
endif()

find_library(RECOVERDYN_KDL_LIBRARY NAMES orocos-kdl)
find_path(RECOVERDYN_KDL_INCLUDE_DIR kdl/chaindynparam.hpp)
if(RECOVERDYN_PEERS_KDL AND RECOVERDYN_KDL_LIBRARY AND RECOVERDYN_KDL_INCLUDE_DIR)
  target_sources(${target} PRIVATE ${dir}/support/kdl_peer.cpp)
  target_include_directories(${target} SYSTEM PRIVATE ${RECOVERDYN_KDL_INCLUDE_DIR})
  target_link_libraries(${target} PRIVATE ${RECOVERDYN_KDL_LIBRARY})
  target_compile_definitions(${target} PRIVATE RECOVERDYN_HAVE_KDL=1)
else()
  recoverdyn_missing_peer(KDL liborocos-kdl-dev)
endif()

if(missing_peers)
  message(STATUS "peers: cross-validating without ${missing_peers}")
endif()
catch_discover_tests(${target} TEST_PREFIX "peers:" PROPERTIES TIMEOUT 600)
