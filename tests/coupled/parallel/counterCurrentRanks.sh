#!/bin/bash
#------------------------------------------------------------------------------
# Parallel test parallel_counter_current_statistics_agree_with_serial
#
# The counter-current study of cases/counterCurrent (gas on) at one
# velocity, the small column (COUNTERCURRENT_SMALL=1: 320 spheres poured,
# 40 fines; U0 = 1.0 m/s), 5 replicates serially and 5 on 2 ranks with the
# DEM divided (simulation.parallel domains: the column cut into two
# columns; the gas on the mesh decomposed into two slabs): the same seeds,
# so replicate k of either is the same bed. On several ranks the gas agrees
# with the serial gas to the linear solvers' tolerance and the pair forces
# are added in another order, so the trajectories part at round-off and
# then as a chaotic flow's do: only the statistics can agree. Pass: for each
# of v_p*, D_perp*, D_par* and the fraction of fines out (percolationStats,
# compared by percolationCompare), the difference between the two series
# is not significant, neither by the paired t-test (replicate k with k)
# nor by Welch's, at the family-wise level of 5 % (Bonferroni over the 4
# scalars and the 2 tests: every p >= 0.05/8). The runs are deterministic,
# so the verdict is the same at every run of the test for a given code.
#
#   counterCurrentRanks.sh [runDir]   runDir: where the runs go (default: mktemp)
#------------------------------------------------------------------------------
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd -P)"
top="$(cd "$here/../../.." && pwd -P)"
source "$here/../support.sh"

requireSolver "$top"
compare="$top/build/utilities/percolationCompare"
[ -x "$compare" ] || fail "no $compare (run ./Allwmake)"
base="${1:-$(mktemp -d "${TMPDIR:-/tmp}/parallelCounterCurrent.XXXXXX")}"
mkdir -p "$base" || fail "cannot create $base"

export percolationTop="$top" COUNTERCURRENT_SMALL=1 COUNTERCURRENT_U0=1.0 COUNTERCURRENT_REPLICATES=5
for series in serial np2; do
    rm -rf "$base/$series"
    cp -r "$top/cases/counterCurrent" "$base/$series" || fail "cannot copy cases/counterCurrent"
    (cd "$base/$series" && ./Allclean > /dev/null 2>&1)
done
setParallelDem "$base/np2" domains
(cd "$base/serial" && PERCOLATION_NP=1 ./Allrun > log.Allrun 2>&1) ||
    fail "the serial series failed: see $base/serial/log.Allrun"
(cd "$base/np2" && PERCOLATION_NP=2 ./Allrun > log.Allrun 2>&1) ||
    fail "the series on 2 ranks failed: see $base/np2/log.Allrun"
for k in 1 2 3 4 5; do
    grep -q "^Parallel: 2 ranks.*the DEM divided" "$base/np2/U1.0/gas$k/log.percolationFoam" ||
        fail "$base/np2/U1.0/gas$k did not run on 2 ranks with the DEM divided"
done

point=postProcessing/counterCurrent/gas/U0=1.0
"$compare" --scalars 'vpSlope*,Dperp*,Dpar*,exitedFraction' --format dat \
    "$base/serial/$point" "$base/np2/$point" > "$base/compare.dat" ||
    fail "percolationCompare failed (see $base/compare.dat)"
awk '
    /^#/ { next }
    {
        n++
        printf "%s: serial %.4g (sd %.2g), 2 ranks %.4g (sd %.2g); 2 ranks - serial %+.3g, paired 95 %% CI %+.3g to %+.3g, p %.3g; Welch p %.3g\n", $1, $4, $5, $6, $7, $8, $9, $10, $13, $21
        if ($3 != 5 || $24 != 5 || $25 != 5) { print "  not 5 replicates each"; bad = 1 }
        if ($13 < 0.05 / 8 || $21 < 0.05 / 8) { print "  a difference at the family-wise 5 % (p < 0.05/8)"; bad = 1 }
    }
    END { exit (n == 4 && !bad) ? 0 : 1 }' "$base/compare.dat" ||
    fail "the counter-current statistics on 2 ranks differ from the serial ones (see above)"

echo "PASS: parallel_counter_current_statistics_agree_with_serial ($base)"
