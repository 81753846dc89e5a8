# ctest entry for a peer engine that was not found at configure time: prints why and exits
# non-zero; the test's SKIP_RETURN_CODE turns that into a visible "Skipped" in ctest.
message(STATUS "SKIPPED: ${PEER} not found at configure time (install ${PACKAGE}); its cross-validation did not run")
message(FATAL_ERROR "skipped")
