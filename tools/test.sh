#!/usr/bin/env bash
# Run the test suite (ctest) on the build made by tools/setup.sh.
# Open MPI as root needs --allow-run-as-root (the tests pass it); OMPI_MCA_io=romio321 avoids
# Open MPI 4.1's ompio hang in collective HDF5 writes.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${1:-$here/build}"
export OMPI_MCA_io=romio321
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# Two cores: run two single-rank tests at once; MPI tests declare their rank count as PROCESSORS.
ctest --test-dir "$build_dir" --output-on-failure -j 2 --timeout 600
