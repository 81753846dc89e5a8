# Sourced by scripts/setup_and_test.sh and scripts/fuzz.sh: the runtime options of the sanitized
# build (build-sanitize). Any report stops the process with a non-zero status:
#   ASan: abort on the first error; leaks (LSan) are errors; the initialization-order checks
#         catch static constructors that read another translation unit's not-yet-built globals.
#   UBSan: the build has -fno-sanitize-recover=all; print the stack of each report.
# Suppressions only for reports inside Debian libraries we cannot change, each explained in
# its file: fuzz/lsan.supp, fuzz/ubsan.supp.
recoverdyn_fuzz_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:check_initialization_order=1:strict_init_order=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$recoverdyn_fuzz_dir/ubsan.supp"
export LSAN_OPTIONS="suppressions=$recoverdyn_fuzz_dir/lsan.supp:print_suppressions=0"
