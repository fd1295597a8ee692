#!/bin/bash
#------------------------------------------------------------------------------
# Parallel test parallel_feed_with_the_dem_divided_keeps_every_particle
#
# Runs tests/coupled/feedHoldUp/case (gas on: glass spheres of 50 um fed at
# 500 per second near the top of a closed box of still air, falling to an
# exit plane; 0.8 s) serially and on 2 ranks with the DEM divided among
# them (simulation.parallel domains: the feed adds particles every outer
# step, and the particles are divided again each time). Pass:
#   - the log of the 2-rank run reports the sub-domains;
#   - nothing lost or made: balance = 0 in every row of holdUp.dat and
#     fed = floor(500 t);
#   - the hold-up: the mean of inBed over the rows from 0.4 s on (the
#     steady state of the serial test) within 5 % of the serial run's;
#   - the feed and exit records of the divided run: each particle fed once
#     in fed.dat, a row of residenceByParticle.dat for each exit, and the
#     net crossings of the bed's bottom (planeFlux.dat) the exited and
#     those below the bed at the end;
#   - simulation.parallel auto with parallelFrom 20 on 2 ranks: the DEM
#     replicated while fewer than 40 fines are present (the bed starts
#     empty), then divided from the outer step that has them (the log says
#     when: about 0.08 s), with balance 0 in every row and the mean
#     hold-up within 5 % of the serial run's.
#
#   feedDomains.sh [runDir]     runDir: where the runs go (default: mktemp)
#------------------------------------------------------------------------------
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd -P)"
top="$(cd "$here/../../.." && pwd -P)"
source "$here/../support.sh"

requireSolver "$top"
base="${1:-$(mktemp -d "${TMPDIR:-/tmp}/parallelFeed.XXXXXX")}"
mkdir -p "$base" || fail "cannot create $base"
caseDir="$top/tests/coupled/feedHoldUp/case"

serial="$(copyCase "$caseDir" "$base/serial")" || exit 1
runRanks "$top" "$serial" 1
dir="$(copyCase "$caseDir" "$base/np2")" || exit 1
setParallelDem "$dir" domains
runRanks "$top" "$dir" 2
grep -q "^DEM sub-domains (simulation.parallel domains)" "$dir/log.percolationFoam" ||
    fail "$dir/log.percolationFoam does not report the DEM's sub-domains"

table="$dir/postProcessing/holdUp/0/holdUp.dat"
[ -f "$table" ] || fail "no $table"
awk '!/^#/ {
        ++rows
        if ($10 != 0) { printf "row t = %s: balance %s\n", $1, $10; bad = 1 }
        if ($2 != int(500 * $1 + 1e-9)) { printf "row t = %s: fed %s, not floor(500 t)\n", $1, $2; bad = 1 }
    }
    END { if (rows < 80) { print "only " rows " rows"; bad = 1 }; exit bad }' "$table" ||
    fail "2 ranks: particles lost, made or fed wrongly (above)"

meanInBed()
{
    awk '!/^#/ && $1 >= 0.4 - 1e-9 { s += $4; ++n } END { if (n) printf "%.4f", s / n }' "$1"
}
ms="$(meanInBed "$serial/postProcessing/holdUp/0/holdUp.dat")"
mp="$(meanInBed "$table")"
awk -v a="$ms" -v b="$mp" 'BEGIN { d = (b - a) / a; if (d < 0) d = -d; exit !(a > 0 && d <= 0.05) }' ||
    fail "2 ranks: mean hold-up $mp against $ms serially (limit 5 %)"
echo "2 ranks, DEM divided: balance 0 in every row; mean hold-up from 0.4 s $mp against $ms serially (limit 5 %)"

records="$dir/postProcessing/holdUp/0"
awk 'FNR == 1 { f++ }
     /^#/ || NF == 0 { next }
     f == 1 { fed = $2; below = $8; exited = $9; next }
     f == 2 { n++; if (seen[$2]++) twice++; next }
     f == 3 { passed++; next }
     { net += $13 - $14 }
     END {
         printf "2 ranks: fed.dat %d rows (fed %d, %d twice); residenceByParticle.dat %d rows (exited %d); net down through the bottom %d (exited + below %d)\n", n, fed, twice, passed, exited, net, exited + below
         exit (n == fed && !twice && passed == exited && net == exited + below) ? 0 : 1
     }' "$table" "$records/fed.dat" "$records/residenceByParticle.dat" "$records/planeFlux.dat" ||
    fail "2 ranks: the feed, exit or crossing records miss particles (above)"
# auto: replicated, then divided once the fed fines are 20 a rank
auto="$(copyCase "$caseDir" "$base/auto")" || exit 1
setParallelDem "$auto" auto 20
runRanks "$top" "$auto" 2
grep -q "^DEM: simulation.parallel auto: 0 mobile particles per rank at t = [0-9.e-]* s, every rank advances every particle" \
    "$auto/log.percolationFoam" || fail "auto: $auto/log.percolationFoam does not start replicated"
switch="$(grep -m1 "^DEM: simulation.parallel auto: .* the DEM divided among the ranks from now on" "$auto/log.percolationFoam")" ||
    fail "auto: $auto/log.percolationFoam never divides the DEM"
ts="$(sed -n 's/.* at t = \([^ ]*\) s,.*/\1/p' <<< "$switch")"
awk -v t="$ts" 'BEGIN { exit !(t >= 0.075 && t < 0.2) }' || fail "auto: divided at t = $ts s (expected from about 0.08 s, the 40th fine)"
grep -q "^DEM sub-domains (simulation.parallel domains)" "$auto/log.percolationFoam" ||
    fail "auto: $auto/log.percolationFoam does not report the DEM's sub-domains"
autoTable="$auto/postProcessing/holdUp/0/holdUp.dat"
awk '!/^#/ { ++rows; if ($10 != 0) { printf "row t = %s: balance %s\n", $1, $10; bad = 1 } }
    END { if (rows < 80) { print "only " rows " rows"; bad = 1 }; exit bad }' "$autoTable" ||
    fail "auto: particles lost or made (above)"
ma="$(meanInBed "$autoTable")"
awk -v a="$ms" -v b="$ma" 'BEGIN { d = (b - a) / a; if (d < 0) d = -d; exit !(a > 0 && d <= 0.05) }' ||
    fail "auto: mean hold-up $ma against $ms serially (limit 5 %)"
echo "2 ranks, auto from 20 a rank: replicated, then divided at t = $ts s; balance 0 in every row; mean hold-up from 0.4 s $ma against $ms serially (limit 5 %)"
echo "PASS"
