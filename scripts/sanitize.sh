#!/usr/bin/env bash
# Builds everything with AddressSanitizer + UndefinedBehaviorSanitizer into build-sanitize/
# (optimised with -O1 and debug information, so reports have lines and the suite stays within
# CI's time) and runs the whole test suite there. Any sanitizer finding aborts its test, so a
# green run means no finding. Extra arguments go to ctest (e.g. -R Climate).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${WORKABILITY_SANITIZE_BUILD_DIR:-$root/build-sanitize}"
bash "$root/scripts/install-deps.sh"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
  -DWORKABILITY_SANITIZE=ON -DWORKABILITY_BUILD_BENCH=OFF -DWORKABILITY_WERROR="${WORKABILITY_WERROR:-OFF}" \
  -DWORKABILITY_MPI=OFF >/dev/null
# (MPI off: OpenMPI keeps allocations past MPI_Finalize, which LeakSanitizer reports; the MPI
# sweep's test runs in the normal build.)
cmake --build "$build" -j "$(nproc)"
# detect_leaks: a leak is a finding too; halt_on_error keeps the first report readable.
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=1:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
cd "$build"
ctest --output-on-failure -j "$(nproc)" --timeout 1800 "$@"
