#!/usr/bin/env bash
# Instructions per condition of phugoid.modes_batch, counted by callgrind (the same on every run,
# unlike times on the shared machine): (instructions with 3 timed calls - with 1) / 2 calls / n,
# one rayon thread. Usage: modes_batch_instructions.sh VENV_PYTHON [N_CONDITIONS]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
py="$1"
n="${2:-5000}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
ir() {
  RAYON_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 valgrind --tool=callgrind \
    --callgrind-out-file="$out/cg.$1" "$py" "$here/modes_batch_cpu.py" "$n" "$1" 2>&1 \
    | grep -o "Collected : [0-9]*" | grep -o "[0-9]*"
}
one=$(ir 1)
three=$(ir 3)
echo "instructions per condition: $(( (three - one) / 2 / n )) (n=$n)"
