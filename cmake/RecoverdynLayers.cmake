# The layers of recoverdyn as libraries, and the check that keeps their includes pointing down.
#
#   recoverdyn_layer(<name> DIRS <dir>... [USES <layer>...] [GENERATOR] [OBJECT] [EXCLUDE <regex>])
#
# declares a layer: the sources under DIRS (relative to the project root) form the library
# recoverdyn_<name>, linked PUBLIC to exactly the layers it USES (recoverdyn_<use>). A layer may
# include its own headers and those of the layers it uses, directly or through them; nothing
# else. GENERATOR layers need GiNaC and are built only with RECOVERDYN_WITH_GENERATOR; they are
# checked either way. OBJECT builds an object library (every object is linked into the program
# that links the layer). EXCLUDE drops matching sources (an executable's main()). A layer with
# headers only is an interface library.
#
# All layers share one include root (the project root), so include directories alone cannot
# stop an upward include. recoverdyn_layer_check() (after the table) therefore adds the target
# recoverdyn_layer_check, on which every layer library depends: it runs cmake/CheckLayers.cmake
# over every source and header of every layer and fails the build with "file:line: ..." for an
# include of a layer the file's layer does not use. It reruns whenever a layer file changes.
include_guard(GLOBAL)

# The files the check reads (and reruns for); CheckLayers.cmake keeps the same list.
set(RECOVERDYN_LAYER_EXTENSIONS cpp hpp h cc hh inc def ipp)

function(recoverdyn_layer name)
  cmake_parse_arguments(ARG "GENERATOR;OBJECT" "EXCLUDE" "DIRS;USES" ${ARGN})
  if(NOT ARG_DIRS)
    message(FATAL_ERROR "recoverdyn_layer(${name}): DIRS is required")
  endif()
  get_property(known GLOBAL PROPERTY RECOVERDYN_LAYERS)
  foreach(use ${ARG_USES})
    if(NOT use IN_LIST known)
      message(FATAL_ERROR "recoverdyn_layer(${name}): uses '${use}', which is not declared above it")
    endif()
  endforeach()
  set_property(GLOBAL APPEND PROPERTY RECOVERDYN_LAYERS ${name})
  set_property(GLOBAL PROPERTY RECOVERDYN_LAYER_${name}_DIRS ${ARG_DIRS})
  set_property(GLOBAL PROPERTY RECOVERDYN_LAYER_${name}_USES ${ARG_USES})
  if(ARG_GENERATOR AND NOT RECOVERDYN_WITH_GENERATOR)
    return()
  endif()

  set(sources)
  foreach(dir ${ARG_DIRS})
    file(GLOB_RECURSE dir_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${dir}/*.cpp)
    list(APPEND sources ${dir_sources})
  endforeach()
  if(ARG_EXCLUDE)
    list(FILTER sources EXCLUDE REGEX "${ARG_EXCLUDE}")
  endif()
  set(target recoverdyn_${name})
  if(NOT sources)
    # Headers only (so far): an interface library, so that the table still links it.
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE ${PROJECT_SOURCE_DIR})
    foreach(use ${ARG_USES})
      target_link_libraries(${target} INTERFACE recoverdyn_${use})
    endforeach()
    return()
  endif()
  if(ARG_OBJECT)
    add_library(${target} OBJECT ${sources})
  else()
    add_library(${target} STATIC ${sources})
  endif()
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
  foreach(use ${ARG_USES})
    target_link_libraries(${target} PUBLIC recoverdyn_${use})
  endforeach()
  target_compile_options(${target} PRIVATE ${RECOVERDYN_WARNINGS})
  add_dependencies(${target} recoverdyn_layer_check)
endfunction()

# Writes the table for cmake/CheckLayers.cmake and adds the recoverdyn_layer_check target.
function(recoverdyn_layer_check)
  get_property(layers GLOBAL PROPERTY RECOVERDYN_LAYERS)
  set(table "# Written by cmake/RecoverdynLayers.cmake from the recoverdyn_layer() table.\n")
  string(APPEND table "set(RECOVERDYN_LAYERS ${layers})\nset(RECOVERDYN_LAYER_EXTENSIONS ${RECOVERDYN_LAYER_EXTENSIONS})\n")
  set(checked_files)
  foreach(layer ${layers})
    get_property(dirs GLOBAL PROPERTY RECOVERDYN_LAYER_${layer}_DIRS)
    get_property(uses GLOBAL PROPERTY RECOVERDYN_LAYER_${layer}_USES)
    string(APPEND table "set(RECOVERDYN_LAYER_${layer}_DIRS ${dirs})\nset(RECOVERDYN_LAYER_${layer}_USES ${uses})\n")
    foreach(dir ${dirs})
      set(patterns)
      foreach(extension ${RECOVERDYN_LAYER_EXTENSIONS})
        list(APPEND patterns ${PROJECT_SOURCE_DIR}/${dir}/*.${extension})
      endforeach()
      file(GLOB_RECURSE dir_files CONFIGURE_DEPENDS ${patterns})
      list(APPEND checked_files ${dir_files})
    endforeach()
  endforeach()
  set(table_file ${CMAKE_BINARY_DIR}/recoverdyn_layers.cmake)
  file(CONFIGURE OUTPUT ${table_file} CONTENT "${table}")
  set_property(GLOBAL PROPERTY RECOVERDYN_LAYER_TABLE ${table_file})
  set(stamp ${CMAKE_BINARY_DIR}/recoverdyn_layer_check.stamp)
  add_custom_command(
    OUTPUT ${stamp}
    COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DTABLE=${table_file} -DSTAMP=${stamp}
            -P ${PROJECT_SOURCE_DIR}/cmake/CheckLayers.cmake
    DEPENDS ${checked_files} ${table_file} ${PROJECT_SOURCE_DIR}/cmake/CheckLayers.cmake
    COMMENT "Checking that every #include points to the file's own layer or a layer it uses"
    VERBATIM)
  add_custom_target(recoverdyn_layer_check ALL DEPENDS ${stamp})
endfunction()
