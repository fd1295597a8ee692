#!/bin/sh
# End-to-end test of the percolation post-processing on synthetic runs with
# known answers (percolationSynthetic: random walkers with drift vp and
# diffusion Dpar inside the bed):
#   1. a sweep of 3 points x 3 replicates -> percolationStats --sweep;
#      the sweep table's vpSlope and D_par against the generator's values
#      (tolerances: 3 % and 20 %, several standard deviations of a mean of
#      3 replicates of 300 walkers, whose relative sd is about 0.06 for D_par);
#   2. a run split into two restart folders gives the same numbers as the
#      run in one folder;
#   3. bad input stops with exit code 1 and names the file and line;
#   4. the gnuplot scripts draw every figure (when gnuplot is installed);
#   5. with 30 % of the fines trapped at random heights, the statistics over
#      the fines that leave (trajectories.dat) give the generator's vp and
#      D_par (3 % and 25 %: about 3 standard deviations of a mean of 3 runs
#      of some 210 leavers, per-run sd of D_par 13 % over 30 seeds), while
#      D_par over all the fines in the bed is several times too large; the
#      residence times of all released: t50 a number, t90 nan (30 % never
#      leave);
#   6. a run without trajectories.dat (as written before it existed) is
#      read: the leaver statistics nan, with a warning;
#   7. percolationCompare on the sweep of 1.: vp 0.12 against 0.06 and the
#      trend of vp over the sweep resolved with the right sign (p < 0.01),
#      exit codes 2 and 1 for a bad command line and a missing folder; the
#      scripts pairedTable and claimTests (with its Holm correction) of
#      cases/percolationSweeps on it.
# Usage: endToEnd.sh SYNTHETIC STATS PLOTDIR WORKDIR COMPARE
set -eu
gen=$1
stats=$2
plots=$3
work=$4
compare=$5
sweeps="$(cd "$(dirname "$0")/../../../cases/percolationSweeps" && pwd -P)"
rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }

common="--N 300 --dt 2e-4 --write 4e-3"
args=""
for point in "0.001 0.12 1.5e-5" "0.01 0.09 2e-5" "0.05 0.06 2.5e-5"; do
    set -- $point
    args="$args --sweep muR $1"
    for k in 1 2 3; do
        run="$work/muR$1/run$k"
        "$gen" --out "$run" --seed "$k$(echo "$1" | tr -d .)" --vp "$2" --Dpar "$3" $common > /dev/null
        args="$args $run"
    done
done
"$stats" --out "$work/out" --label synthetic --group fines $args > "$work/stats.log"

# 1. sweep.dat: 1 muR, 13 vpSlopeMean[m/s], 19 DparMean[m2/s]
awk '!/^#/ {
    vp = ($1 == 0.001) ? 0.12 : ($1 == 0.01) ? 0.09 : 0.06;
    dp = ($1 == 0.001) ? 1.5e-5 : ($1 == 0.01) ? 2e-5 : 2.5e-5;
    n++;
    if ($2 != 3) { print "point " $1 ": " $2 " runs, expected 3"; bad = 1 }
    if (($13 - vp) / vp > 0.03 || (vp - $13) / vp > 0.03) { print "point " $1 ": vpSlope " $13 ", expected " vp; bad = 1 }
    if (($19 - dp) / dp > 0.2 || (dp - $19) / dp > 0.2) { print "point " $1 ": D_par " $19 ", expected " dp; bad = 1 }
    printf "point %s: vpSlope %.4g (true %g), D_par %.4g (true %g)\n", $1, $13, vp, $19, dp
}
END { if (n != 3) { print "expected 3 rows, found " n; bad = 1 } exit bad }' "$work/out/sweep.dat" \
    || fail "sweep table differs from the generator's values"
for f in summary.dat summary.txt points.txt label.txt muR=0.01/meanVelocity.dat \
         muR=0.01/dispersion.dat muR=0.01/rtdCumulative.dat muR=0.01/rtdHistogram.dat \
         muR=0.01/tracer_1.dat muR=0.01/porosityRadial.dat muR=0.01/runs.dat; do
    [ -s "$work/out/$f" ] || fail "missing output $f"
done

# 2. restart folders
"$gen" --out "$work/split" --seed 7 $common --restartAt 0.7 > /dev/null
"$gen" --out "$work/whole" --seed 7 $common > /dev/null
[ -d "$work/split/postProcessing/percolation/0.7" ] || fail "no restart folder written"
"$stats" --out "$work/outSplit" "$work/split" > /dev/null
"$stats" --out "$work/outWhole" "$work/whole" > /dev/null
grep -v '^#' "$work/outSplit/all/runs.dat" > "$work/a.txt"
grep -v '^#' "$work/outWhole/all/runs.dat" > "$work/b.txt"
cmp -s "$work/a.txt" "$work/b.txt" || fail "a run split at a restart differs from the whole run"
echo "restart folders: merged run identical to the whole run"

# 3. bad input
bad="$work/bad"
cp -r "$work/whole" "$bad"
sed -i '5s/.*/0.008 300 0 0.155/' "$bad/postProcessing/percolation/0/samples.dat"
if "$stats" --out "$work/outBad" "$bad" 2> "$work/bad.log"; then
    fail "bad input accepted"
fi
grep -q "samples.dat:5: expected 8 columns" "$work/bad.log" || fail "bad input message: $(cat "$work/bad.log")"
echo "bad input: $(cat "$work/bad.log")"
if "$stats" --out "$work/outBad" --sweep muR 1 "$bad" --sweep Dd 2 "$bad" 2> "$work/bad.log"; then
    fail "mixed sweep parameters accepted"
fi

# 4. plots
if command -v gnuplot > /dev/null 2>&1; then
    "$plots/plotAll" "$work/out" "$work/png" > "$work/plots.log"
    for f in fig03_meanVelocity fig04_tracerVelocity fig05_cumulativeRtd fig06_variances \
             fig07_sweepVelocity fig08_rtdHistogram fig09_sweepDispersion porosityRadial; do
        [ -s "$work/png/$f.png" ] || fail "no $f.png"
    done
    # The same sweep as a D/d and a force sweep, and two series in one figure.
    for n in 10_sweepVelocity 11_sweepDispersion 12_sweepVelocity 13_sweepDispersion; do
        gnuplot -e "dirs='$work/out $work/out'; png='$work/png'" "$plots/fig$n.gp"
        [ -s "$work/png/fig$n.png" ] || fail "no fig$n.png"
    done
    echo "plots: $(ls "$work/png" | wc -l) PNG files in $work/png"
else
    echo "gnuplot not installed: plots not tested"
fi
# 5. trapped fines
targs=""
for k in 1 2 3; do
    "$gen" --out "$work/trapped/run$k" --seed "9$k" --trapped 0.3 --vp 0.1 --Dpar 1.5e-5 $common > /dev/null
    targs="$targs $work/trapped/run$k"
done
"$stats" --out "$work/outTrapped" --group fines $targs > /dev/null 2> "$work/trapped.log" ||
    fail "percolationStats failed on the trapped runs: $(cat "$work/trapped.log")"
awk '/^# 1:/ { for (i = 2; i <= NF; i++) { split($i, a, ":"); c = a[2]; sub(/\[.*/, "", c); col[c] = a[1] } next }
     /^#/ { next }
     {
        vp = $col["vpSlopeLeaversMean"]; dl = $col["DparLeaversMean"]; da = $col["DparMean"]
        f = $col["exitedFractionMean"]; t50 = $col["t50ReleasedMean"]; t90 = $col["t90ReleasedMean"]
        printf "trapped 30 %%: leavers vpSlope %.4g (true 0.1), D_par %.4g (true 1.5e-5); all in the bed D_par %.4g; left %.3f, t50 %.4g s, t90 %s\n", vp, dl, da, f, t50, t90
        if ((vp - 0.1) / 0.1 > 0.03 || (0.1 - vp) / 0.1 > 0.03) { print "vpSlopeLeavers off"; bad = 1 }
        if ((dl - 1.5e-5) / 1.5e-5 > 0.25 || (1.5e-5 - dl) / 1.5e-5 > 0.25) { print "DparLeavers off"; bad = 1 }
        if (!(da > 3 * 1.5e-5)) { print "D_par over all the fines is not distorted by the trapped"; bad = 1 }
        if (!(f > 0.6 && f < 0.8)) { print "exitedFraction " f ", expected about 0.7"; bad = 1 }
        if (t50 == "nan" || !(t50 > 0)) { print "t50Released not a number"; bad = 1 }
        if (t90 != "nan") { print "t90Released " t90 ": fewer than 90 % left, expected nan"; bad = 1 }
        n++
     }
     END { exit bad || n != 1 }' "$work/outTrapped/summary.dat" || fail "statistics over the fines that leave"
grep -q "all released | leavers" "$work/outTrapped/summary.txt" || fail "summary.txt: no side-by-side table"
[ -s "$work/outTrapped/all/dispersionLeavers_1.dat" ] && [ -s "$work/outTrapped/all/dispersionLeavers.dat" ] ||
    fail "no dispersionLeavers files"

# 6. a run without trajectories.dat
"$gen" --out "$work/old" --seed 7 $common --trajectoryEvery 0 > /dev/null
[ -e "$work/old/postProcessing/percolation/0/trajectories.dat" ] && fail "--trajectoryEvery 0 wrote trajectories.dat"
"$stats" --out "$work/outOld" "$work/old" > /dev/null 2> "$work/old.log" || fail "a run without trajectories.dat: $(cat "$work/old.log")"
grep -q "no trajectories.dat" "$work/old.log" || fail "no warning for the missing trajectories.dat: $(cat "$work/old.log")"
awk '/^# 1:/ { for (i = 2; i <= NF; i++) { split($i, a, ":"); c = a[2]; sub(/\[.*/, "", c); col[c] = a[1] } next }
     /^#/ { next }
     { if ($col["DparLeavers"] != "nan" || $col["Dpar"] == "nan") bad = 1 }
     END { exit bad }' "$work/outOld/all/runs.dat" || fail "without trajectories.dat: DparLeavers should be nan, Dpar a number"
echo "without trajectories.dat: read, leaver statistics nan, warned"

# 7. percolationCompare, pairedTable, claimTests
"$compare" --format dat --scalars 'vpSlope*,DparLeavers*' "$work/out/muR=0.001" "$work/out/muR=0.05" \
    > "$work/compare.dat" || fail "percolationCompare failed"
awk '/^# 1:/ { for (i = 2; i <= NF; i++) { split($i, a, ":"); col[a[2]] = a[1] } next }
     /^#/ { next }
     $1 == "vpSlope*" { n++; if (!($col["pairedEffect"] < -0.05 && $col["pairedP"] < 0.01 && $col["welchP"] < 0.01 && $col["nPairs"] == 3)) bad = 1
                        printf "percolationCompare muR=0.05 - muR=0.001: vpSlope* %.4g, p paired %.3g, Welch %.3g\n", $col["pairedEffect"], $col["pairedP"], $col["welchP"] }
     $1 == "DparLeavers*" { n++; if (!($col["pairedEffect"] > 0)) bad = 1 }
     END { exit bad || n != 2 }' "$work/compare.dat" || fail "percolationCompare: $(cat "$work/compare.dat")"
"$compare" --trend --log --expect negative --scalars 'vpSlope*' --format dat "$work/out" > "$work/trend.dat" ||
    fail "percolationCompare --trend failed"
awk '/^# 1:/ { for (i = 2; i <= NF; i++) { split($i, a, ":"); col[a[2]] = a[1] } next }
     /^#/ { next }
     { n++; if (!($col["blockedSlope"] < 0 && $col["blockedP"] < 0.01 && $NF == "yes")) bad = 1 }
     END { exit bad || n != 1 }' "$work/trend.dat" || fail "percolationCompare --trend: $(cat "$work/trend.dat")"
set +e
"$compare" --frobnicate "$work/out" > /dev/null 2>&1; [ $? -eq 2 ] || fail "percolationCompare: a bad option should exit 2"
"$compare" "$work/out/none" "$work/out/muR=0.01" > /dev/null 2> "$work/compare.err"; code=$?
set -e
[ "$code" -eq 1 ] && grep -q "none/runs.dat: cannot open" "$work/compare.err" ||
    fail "percolationCompare: a missing point should exit 1 naming runs.dat: $(cat "$work/compare.err")"
mkdir -p "$work/sweeps/muR/postProcessing"
ln -sfn "$work/out" "$work/sweeps/muR/postProcessing/percolationStats"
PATH="$(dirname "$compare"):$PATH" "$sweeps/pairedTable" "$work/sweeps/muR" muR=0.001 > "$work/paired.md" ||
    fail "pairedTable failed"
[ "$(grep -c '^| muR=0.0[15] - muR=0.001 |' "$work/paired.md")" -eq 14 ] ||
    fail "pairedTable: expected 2 points x 7 scalars: $(cat "$work/paired.md")"
PATH="$(dirname "$compare"):$PATH" "$sweeps/claimTests" "$work/sweeps" > "$work/claims.md" 2> /dev/null ||
    fail "claimTests failed"
grep -q '^| vpSlope\* | all | 9 at 3 points | .* | yes |$' "$work/claims.md" &&
    grep -q '^height: no statistics' "$work/claims.md" ||
    fail "claimTests: $(head -n 30 "$work/claims.md")"
# Holm over the family (14 tests here): 2b's p 0.000118 is the fifth
# smallest, adjusted to the running maximum of (m - r + 1) p, which is the
# fourth's 11 x 0.000113 = 0.00124 (Bonferroni would give 0.00165)
grep -q 'Holm-Bonferroni at 5 % (14 tests)' "$work/claims.md" &&
    grep -q '^| 2b (muR) | Dpar\* (all) | 0.000118 | 0.00124 | yes | the same |$' "$work/claims.md" ||
    fail "claimTests, Holm: $(sed -n '/Holm-Bonferroni/,$p' "$work/claims.md")"
echo "percolationCompare, pairedTable, claimTests: as expected"
echo "PASS"
