#!/bin/sh
# Regenerates the CalculiX reference results of the one-element homogeneous tests:
# runs each deck with ccx (Debian calculix-ccx 2.20) in a temporary directory and writes
# <deck>.csv with columns time,u1,u2,u3,rf3 (corner node 7 displacement, summed top reaction).
#   sh crates/materials/tests/ccx/run.sh
set -eu
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$here"/*.inp "$here"/cube.inc "$work"/
for deck in foam_uniaxial ogden_uniaxial neohooke_uniaxial; do
    (cd "$work" && ccx -i "$deck" > "$deck.log" 2>&1) || { cat "$work/$deck.log"; exit 1; }
    awk '
        /displacements \(vx,vy,vz\) for set CORNER/ { t = $NF; mode = "u"; next }
        /total force \(fx,fy,fz\) for set TOP/ { mode = "rf"; next }
        NF == 4 && mode == "u" { u1 = $2; u2 = $3; u3 = $4; mode = "" }
        NF == 3 && mode == "rf" { printf "%s,%s,%s,%s,%s\n", t, u1, u2, u3, $3; mode = "" }
        BEGIN { print "time,u1,u2,u3,rf3" }
    ' "$work/$deck.dat" > "$here/$deck.csv"
    echo "$deck: $(($(wc -l < "$here/$deck.csv") - 1)) increments"
done
