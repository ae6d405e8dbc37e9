#!/usr/bin/env bash
# Full-size film-dynamics validations (paper Appendix B; acceptance items 2-5). Writes CSVs,
# docs/validation/film/summary.txt and the figures of docs/validation/film_dynamics.md.
# Usage: tools/film_validation.sh [build-dir]   (about 15 minutes on one core)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$here/build}"
out="$here/docs/validation/film"
exe="$build/tests/film/film_validation"
cmake --build "$build" --target film_validation
mkdir -p "$out"
summary="$out/summary.txt"
: > "$summary"
run() { echo "+ film_validation $*" | tee -a "$summary"; "$exe" "$@" | tee -a "$summary"; }

# 2. Capillary wave on a bubble (Fig. 18): γ = 1.1e-5 N/m, 2h = 800 nm, R = 0.8 m.
for n in 1000 2000 4000 8000 16000; do
  run capillary-wave "$out/capillary_wave_N$n.csv" --particles $n --end 12.5 --fit_from 0.5 --fit_to 1.6
done
for k in 3 5 6; do
  run capillary-wave "$out/capillary_wave_N4000_k$k.csv" --particles 4000 --end 12.5 --fit_from 0.5 --fit_to 1.6 --kernel_radius $k
done
run capillary-modes "$out/capillary_modes_N4000.csv" --particles 4000
run capillary-modes "$out/capillary_modes_N16000.csv" --particles 16000

# 4. Flat film: at rest, jittered (with and without the −1 of eq. 20), thickness bump.
run flat-rest "$out/flat_rest.csv" --side 40 --end 0.5
run flat-jitter "$out/flat_jitter.csv" --side 40 --end 0.5 --hexagonal 0
run flat-jitter "$out/flat_jitter_offset.csv" --side 40 --end 0.5 --offset 1 --hexagonal 0
run flat-rest "$out/flat_rest_square.csv" --side 40 --end 1.5 --hexagonal 0
run flat-bump "$out/flat_bump.csv" --side 40 --end 0.3 --bump 0.2

# 5. Closed bubble at rest for 10 s.
run bubble-rest "$out/bubble_rest.csv" --particles 4000 --end 10

# 3. Numerical vs advected height, disk R = 0.2 m, 100 frames at 10 fps (Fig. 19).
run height "$out/height.csv" --spacing 0.005 --alpha_h 0.1 --frames 100

/usr/bin/python3 "$here/tools/plot_film_validation.py" "$out"
