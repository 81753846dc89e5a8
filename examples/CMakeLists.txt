# A minimal application on generated kernels (see README.md): paper 1 Fig. 2 two-link arm with
# a failed first joint, driven to a set point through the second joint by the failure-recovery
# controller of eq. (12).
cmake_minimum_required(VERSION 3.20)
project(recoverdyn_example LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(RECOVERDYN_EXECUTABLE "" CACHE FILEPATH "recoverdyn generator binary (e.g. build/recoverdyn)")

include(${CMAKE_CURRENT_SOURCE_DIR}/../cmake/RecoverdynAddRobot.cmake)
recoverdyn_add_robot(TARGET two_link_kernels DESCRIPTION ../robots/pd1991_fixed_2link.yaml)

add_executable(recovery_example recovery_example.cpp)
target_link_libraries(recovery_example PRIVATE two_link_kernels)
target_compile_options(recovery_example PRIVATE -Wall -Wextra -Werror -pedantic)
