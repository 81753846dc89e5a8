# recoverdyn_add_robot(TARGET <name> DESCRIPTION <robot.yaml> [OUTPUT_DIRECTORY <dir>])
#
# Generates the C++ kernels of a robot description with `recoverdyn generate` at build time
# and exposes them as the static library <name>: `#include "<robot>/<robot>.hpp"` (and the
# optional "<robot>/<robot>_eigen.hpp"), namespace recoverdyn::generated::<robot>, where
# <robot> is the description's `robot:` name. The kernels are regenerated whenever the
# description or the generator changes. The generator is
#   - the `recoverdyn` target when this file is included by the recoverdyn project itself,
#   - else RECOVERDYN_EXECUTABLE (a built recoverdyn binary),
#   - else (no GiNaC anywhere) the committed output in <recoverdyn>/generated/<robot>, used as is.
# The library needs only the C++17 standard library.
include_guard(GLOBAL)
set(RECOVERDYN_ROOT "${CMAKE_CURRENT_LIST_DIR}/.." CACHE INTERNAL "recoverdyn source tree")

function(recoverdyn_add_robot)
  cmake_parse_arguments(ARG "" "TARGET;DESCRIPTION;OUTPUT_DIRECTORY" "" ${ARGN})
  if(NOT ARG_TARGET OR NOT ARG_DESCRIPTION)
    message(FATAL_ERROR "recoverdyn_add_robot: TARGET and DESCRIPTION are required")
  endif()
  get_filename_component(description "${ARG_DESCRIPTION}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  if(NOT EXISTS "${description}")
    message(FATAL_ERROR "recoverdyn_add_robot: ${description} does not exist")
  endif()
  file(STRINGS "${description}" robot_line REGEX "^robot:")
  string(REGEX REPLACE "^robot:[ \t]*([A-Za-z0-9_]+).*$" "\\1" robot "${robot_line}")
  if(NOT robot MATCHES "^[A-Za-z_][A-Za-z0-9_]*$")
    message(FATAL_ERROR "recoverdyn_add_robot: no `robot: <name>` line in ${description}")
  endif()
  if(ARG_OUTPUT_DIRECTORY)
    set(root "${ARG_OUTPUT_DIRECTORY}")
  else()
    set(root "${CMAKE_CURRENT_BINARY_DIR}/recoverdyn_generated")
  endif()

  if(TARGET recoverdyn)
    set(generator "$<TARGET_FILE:recoverdyn>")
    set(generator_dependency recoverdyn)
  elseif(RECOVERDYN_EXECUTABLE)
    set(generator "${RECOVERDYN_EXECUTABLE}")
    set(generator_dependency "${RECOVERDYN_EXECUTABLE}")
  endif()

  if(DEFINED generator)
    set(out "${root}/${robot}")
    get_filename_component(label "${description}" NAME)
    add_custom_command(
      OUTPUT "${out}/${robot}.hpp" "${out}/${robot}.cpp" "${out}/${robot}_eigen.hpp" "${out}/${robot}_kernel_table.cpp"
      COMMAND "${generator}" generate "${description}" -o "${out}" --label "${label}"
      DEPENDS "${description}" ${generator_dependency}
      COMMENT "recoverdyn: generating the kernels of ${robot}"
      VERBATIM)
    set(include_root "${root}")
  else()
    set(out "${RECOVERDYN_ROOT}/generated/${robot}")
    if(NOT EXISTS "${out}/${robot}.cpp")
      message(FATAL_ERROR "recoverdyn_add_robot: no generator (set RECOVERDYN_EXECUTABLE) and no committed ${out}")
    endif()
    message(STATUS "recoverdyn_add_robot: no generator; using the committed kernels in ${out}")
    set(include_root "${RECOVERDYN_ROOT}/generated")
  endif()

  add_library(${ARG_TARGET} STATIC "${out}/${robot}.cpp" "${out}/${robot}.hpp")
  target_include_directories(${ARG_TARGET} PUBLIC "${include_root}")
  target_compile_features(${ARG_TARGET} PUBLIC cxx_std_17)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${ARG_TARGET} PRIVATE -Wall -Wextra -Werror -pedantic)
  endif()
  set_target_properties(${ARG_TARGET} PROPERTIES RECOVERDYN_ROBOT "${robot}")
endfunction()
