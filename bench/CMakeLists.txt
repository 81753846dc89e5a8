# Benchmarks: recoverdyn's generated kernels against MuJoCo, DART and KDL on the same
# robots, states and machine, in one process (bench/kernel_bench.cpp), and the generator's wall
# time / peak memory against SymPy (scripts/run_benchmarks.sh, bench/sympy/). Google Benchmark.
find_package(benchmark REQUIRED)

find_library(RECOVERDYN_BENCH_MUJOCO_LIBRARY NAMES mujoco)
find_path(RECOVERDYN_BENCH_MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(RECOVERDYN_BENCH_DART_LIBRARY NAMES dart)
find_path(RECOVERDYN_BENCH_DART_INCLUDE_DIR dart/dynamics/Skeleton.hpp)
find_library(RECOVERDYN_BENCH_KDL_LIBRARY NAMES orocos-kdl)
find_path(RECOVERDYN_BENCH_KDL_INCLUDE_DIR kdl/chaindynparam.hpp)

set(peers ${PROJECT_SOURCE_DIR}/tests/peers/support)
add_executable(recoverdyn_kernel_bench
  kernel_bench.cpp
  # The peer models are the cross-validation's own: PeerRobot from the RobotDescription,
  # MuJoCo's MJCF writer, the DART skeleton and the KDL chain builders. bench_peers.cpp times
  # them directly (the tests' PeerEngine interface allocates on every call).
  ${peers}/peer_robot.cpp ${peers}/mujoco_peer.cpp ${peers}/dart_peer.cpp ${peers}/kdl_peer.cpp
  bench_peers.cpp)
target_include_directories(recoverdyn_kernel_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_include_directories(recoverdyn_kernel_bench SYSTEM PRIVATE
  ${RECOVERDYN_BENCH_MUJOCO_INCLUDE_DIR} ${RECOVERDYN_BENCH_DART_INCLUDE_DIR} ${RECOVERDYN_BENCH_KDL_INCLUDE_DIR})
# MuJoCo: linked directly (Debian's mujoco::mujoco target points at a missing qhull include).
target_link_libraries(recoverdyn_kernel_bench PRIVATE recoverdyn_generator recoverdyn_robots recoverdyn_runtime benchmark::benchmark
  ${RECOVERDYN_BENCH_MUJOCO_LIBRARY} ${RECOVERDYN_BENCH_DART_LIBRARY} ${RECOVERDYN_BENCH_KDL_LIBRARY}
  fmt::fmt Eigen3::Eigen)
target_compile_definitions(recoverdyn_kernel_bench PRIVATE RECOVERDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(recoverdyn_kernel_bench PRIVATE ${RECOVERDYN_WARNINGS})
# Debian's DART and KDL use 16-byte Eigen alignment: the peer-facing code (this executable) is
# built that way under -march=native; the kernels (recoverdyn_runtime) are not affected.
if(CMAKE_CXX_FLAGS MATCHES "-march=native")
  target_compile_definitions(recoverdyn_kernel_bench PRIVATE EIGEN_MAX_ALIGN_BYTES=16 EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()
set_target_properties(recoverdyn_kernel_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)

# Speed parity of a robot compiled at run time (generator/compile) with the built-in one.
add_executable(recoverdyn_runtime_parity_bench runtime_parity_bench.cpp)
target_include_directories(recoverdyn_runtime_parity_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(recoverdyn_runtime_parity_bench PRIVATE recoverdyn_generator recoverdyn_robots recoverdyn_runtime
  benchmark::benchmark)
target_compile_definitions(recoverdyn_runtime_parity_bench PRIVATE RECOVERDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(recoverdyn_runtime_parity_bench PRIVATE ${RECOVERDYN_WARNINGS})
set_target_properties(recoverdyn_runtime_parity_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)

# The emitted derivative kernels against finite differences of the value kernels.
add_executable(recoverdyn_derivatives_bench derivatives_bench.cpp)
target_include_directories(recoverdyn_derivatives_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(recoverdyn_derivatives_bench PRIVATE recoverdyn_robots recoverdyn_runtime benchmark::benchmark)
target_compile_options(recoverdyn_derivatives_bench PRIVATE ${RECOVERDYN_WARNINGS})
set_target_properties(recoverdyn_derivatives_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)

# The stiff integrators with the exact closed-loop Jacobian against finite differences.
add_executable(recoverdyn_stiff_jacobian_bench stiff_jacobian_bench.cpp)
target_include_directories(recoverdyn_stiff_jacobian_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(recoverdyn_stiff_jacobian_bench PRIVATE recoverdyn_robots recoverdyn_runtime benchmark::benchmark)
target_compile_definitions(recoverdyn_stiff_jacobian_bench PRIVATE RECOVERDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(recoverdyn_stiff_jacobian_bench PRIVATE ${RECOVERDYN_WARNINGS})
set_target_properties(recoverdyn_stiff_jacobian_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
