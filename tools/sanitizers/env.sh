# Sourced by .ci/run and tools/fuzz.sh: the runtime options of a GBARAM_SANITIZE
# build (ASan + UBSan), so that any report ends the program with a non-zero
# exit code and the test, or fuzz run, that caused it fails. Programs that the
# tests spawn (gbaram-slam, scip-emulator, ...) inherit them.
#   halt_on_error=1       the first report ends the program (with
#                         -fno-sanitize-recover=all UBSan does so anyway)
#   detect_leaks=1        LeakSanitizer at exit (checked to work on this
#                         machine: a deliberate leak is reported, exit 1)
#   strict_string_checks, check_initialization_order: cheap extra checks
#   (detect_stack_use_after_return is left out: it keeps every stack frame
#   on a fake stack, which slows the whole suite, and .ci/run must stay
#   under 30 minutes; set GBARAM_ASAN_EXTRA=detect_stack_use_after_return=1
#   to add it in a longer local run)
#   max_allocation_size_mb=2048  a single allocation over 2 GiB is a report:
#                         the hostile-input tests' address-space limit, which
#                         ASan's shadow memory rules out (tests/support/AddressLimit.h)
# GBARAM_SAN_DIR: this folder (suppression files for MRPT/Boost, if any).
GBARAM_SAN_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:strict_string_checks=1:check_initialization_order=1:max_allocation_size_mb=2048${GBARAM_ASAN_EXTRA:+:$GBARAM_ASAN_EXTRA}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$GBARAM_SAN_DIR/lsan.supp:print_suppressions=0"
