# The layer check (cmake/CheckLayers.cmake, run by every build through recoverdyn_layer_check):
# it passes on the project's own tree, and on upward/, a copy of the layer directories holding
# deliberate violations, it fails and names each offending file and line. Runs without GiNaC.
get_property(_table GLOBAL PROPERTY RECOVERDYN_LAYER_TABLE)
add_test(NAME "layers:every include of the project follows the layer table"
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DTABLE=${_table}
                 -P ${PROJECT_SOURCE_DIR}/cmake/CheckLayers.cmake)
add_test(NAME "layers:an upward include fails the check with file and line"
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/upward -DTABLE=${_table}
                 -DCHECKER=${PROJECT_SOURCE_DIR}/cmake/CheckLayers.cmake
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_violations.cmake)
