#!/usr/bin/env bash
# Regenerates the committed CalculiX cross-check of the virtual ISO 3386-1 test:
#   iso3386_id07.inp  the deck seatlab writes for library foam ID07 (4x4x4 C3D8, bonded plates)
#   iso3386_id07.dat  its CalculiX 2.20 result (*NODE PRINT of U and RF on TOP per increment)
# Usage (from the repository root, after building the CLI):
#   cargo build --release -p seatlab
#   bash crates/foam/tests/data/regenerate.sh [path/to/seatlab]
# Threads as in shared/reference/calculix-facts.md (ccx uses 1 CPU unless told).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
seatlab="$(realpath "${1:-${CARGO_TARGET_DIR:-target}/release/seatlab}")"
command -v ccx >/dev/null || { echo "ccx not found (apt-get install calculix-ccx)" >&2; exit 1; }
export OMP_NUM_THREADS=2 CCX_NPROC_STIFFNESS=2 CCX_NPROC_EQUATION_SOLVER=2 CCX_NPROC_RESULTS=2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$seatlab" foam test ID07 --deck-only --out "$tmp"
cp "$tmp/ID07_iso3386.inp" "$here/iso3386_id07.inp"
if ! (cd "$tmp" && ccx -i ID07_iso3386 >ccx.log 2>&1) || grep -q '\*ERROR' "$tmp/ccx.log"; then
    echo "ccx failed:" >&2
    grep -A3 '\*ERROR' "$tmp/ccx.log" >&2 || tail -20 "$tmp/ccx.log" >&2
    exit 1
fi
cp "$tmp/ID07_iso3386.dat" "$here/iso3386_id07.dat"
echo "iso3386_id07.dat: $(grep -c 'forces (fx,fy,fz) for set TOP' "$here/iso3386_id07.dat") increments"
