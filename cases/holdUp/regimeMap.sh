#!/bin/bash
#------------------------------------------------------------------------------
# The regime map of the hold-up study (docs/holdUp.md): from one or more
# sweeps of Allrun (copies of this case, each run to its end: their
# postProcessing/holdUp/), each U0 of a sweep classed against the first U0
# of that sweep (U0 = 0) with Welch's test at 5 % (percolationCompare):
#
#   3 carried over  the fines above the bed (mean over the last second) at
#                   least twice those at U0 = 0 and more at 5 %, or fines
#                   lost from the balance
#   2 loading       the fines at rest in the bed more at 5 %, or their growth
#                   rate over the last HOLDUP_RATE_WINDOW s (Allrun) higher at 5 %
#   1 slowed        the moving fines in the bed more at 5 %, those at rest not
#   0 free          none of these (the fines in the bed, at rest and moving,
#                   not different from U0 = 0 at 5 %)
#
# the first that holds, in this order. Per sweep, D/d from _D and _d of the
# runs' constant/demProperties (and their frictions mu_r, _muR, and mu_s),
# the feed rate from table.dat, and the
# terminal velocity U_t of a fine alone in the case's gas with the fines'
# drag law (singleSphere: Schiller-Naumann, Cd = 24/Re (1 + 0.15 Re^0.687)
# below Re = 1000, 0.44 above), gravity less buoyancy.
#
#   ./regimeMap.sh OUT.dat SWEEP...     the table; with gnuplot also OUT.png
#                                       (regimeMap.gp)
#   ./regimeMap.sh --terminal-velocity d rhoP rhoG mu g
#                                       U_t [m/s] and Re_t of one fine (SI units)
#------------------------------------------------------------------------------
set -uo pipefail

# terminalVelocity d rhoP rhoG mu g: U_t of Schiller-Naumann by bisection
terminalVelocity()
{
    awk -v d="$1" -v rp="$2" -v rg="$3" -v mu="$4" -v g="$5" 'BEGIN {
        pi = atan2(0, -1); lo = 0; hi = 100
        for (i = 0; i < 200; i++) {
            u = (lo + hi) / 2; re = rg * d * u / mu
            f = (re < 1000 ? 1 + 0.15 * re ^ 0.687 : 0.44 * re / 24) * 3 * pi * mu * d * u - (rp - rg) * g * pi * d ^ 3 / 6
            if (f > 0) hi = u; else lo = u
        }
        printf "%.4g %.4g\n", u, rg * d * u / mu }'
}

if [ "${1:-}" = "--terminal-velocity" ]; then
    [ "$#" -eq 6 ] || { echo "usage: $0 --terminal-velocity d rhoP rhoG mu g" >&2; exit 2; }
    shift
    terminalVelocity "$@"
    exit 0
fi
[ "$#" -ge 2 ] || { echo "usage: $0 OUT.dat SWEEP...  (or --terminal-velocity d rhoP rhoG mu g: U_t [m/s] and Re_t)" >&2; exit 2; }
here="$(cd "${0%/*}" && pwd -P)"
out="$1"
shift

top="${percolationTop:-$(cd "$here/../.." && pwd -P)}"
. "$top/etc/openfoamEnv.sh" run > /dev/null || exit 1
command -v percolationCompare > /dev/null ||
    { echo "percolationCompare missing (build/utilities: run ./Allwmake)" >&2; exit 1; }

# welch SWEEP A B: "effect p pPaired" per scalar of inBed static dynamic
# staticRate above (B - A: Welch's effect and p, and the p of the test
# paired by replicate, the same bed), then the means of above in A and B
welch()
{
    percolationCompare --format dat --scalars inBed,static,dynamic,staticRate,above \
        "$1/postProcessing/holdUp/$2" "$1/postProcessing/holdUp/$3" |
    awk '/^# 1:/ { for (i = 2; i <= NF; i++) { split($i, a, ":"); col[a[2]] = a[1] } next }
         /^#/ { next }
         { printf "%s %s %s ", $col["welchEffect"], $col["welchP"], $col["pairedP"] }
         $1 == "above" { refAbove = $col["meanA"]; meanAbove = $col["meanB"] }
         END { printf "%s %s\n", refAbove, meanAbove }'
}

{
    echo "# Hold-up regimes per (D/d, feed rate, mu_r, U0), each U0 against the first of its sweep (Welch, 5 %); cases/holdUp/regimeMap.sh"
    echo "# regime: 0 free percolation, 1 slowed (moving fines more), 2 loading (fines at rest or their growth rate more), 3 carried over (fines above the bed >= 2 x and more, or lost)"
    echo "# effects: mean at U0 - mean at the first U0; p: two-sided Welch (the regime); pp: two-sided, paired by replicate (the same bed), for information"
    echo "# 1:Dd[-] 2:d[m] 3:feedRate[1/s] 4:U0[m/s] 5:Ut[m/s] 6:U0/Ut[-] 7:regime[-] 8:name 9:inBed 10:pInBed 11:ppInBed 12:static 13:pStatic 14:ppStatic 15:dynamic 16:pDynamic 17:ppDynamic 18:staticRate[1/s] 19:pStaticRate 20:ppStaticRate 21:above 22:pAbove 23:ppAbove 24:aboveRef 25:aboveMean 26:maxBalance[-] 27:sweep 28:muR[m] 29:muS[-]"
    for sweep in "$@"; do
        table="$sweep/postProcessing/holdUp/table.dat"
        [ -f "$table" ] || { echo "$table missing: run the sweep's Allrun to its end" >&2; exit 1; }
        first=$(awk '!/^#/ { print $1; exit }' "$table")
        dict="$sweep/U$first/run1/constant/demProperties"
        value() { foamDictionary -entry "$1" -value "$dict" 2> /dev/null; }
        d=$(value _d) && D=$(value _D) && rhoP=$(value materials/glass/density) &&
        rhoG=$(value gasCoeffs/density) && mu=$(value gasCoeffs/viscosity) &&
        g=$(value simulation/gravity | tr -d '()' | awk '{ print sqrt($1 * $1 + $2 * $2 + $3 * $3) }') &&
        muR=$(value _muR) && muS=$(value materials/glass/slidingFriction) ||
            { echo "cannot read the properties of $dict (foamDictionary)" >&2; exit 1; }
        ut=$(terminalVelocity "$d" "$rhoP" "$rhoG" "$mu" "$g" | awk '{ print $1 }')
        awk '!/^#/ { print $1, $3, $29 }' "$table" | while read -r u0 feed balance; do
            if [ "$u0" = "$first" ]; then
                w="0 1 1 0 1 1 0 1 1 0 1 1 0 1 1 nan nan"
            else
                w=$(welch "$sweep" "U0=$first" "U0=$u0") || exit 1
            fi
            echo "$D $d $feed $u0 $ut $balance $w $(cd "$sweep" && pwd -P) $muR $muS"
        done
    done |
    awk '{
        Dd = $1 / $2; x = $4 / $5
        st = $10; pSt = $11; dy = $13; pDy = $14; sr = $16; pSr = $17; ab = $19; pAb = $20
        if ((ab > 0 && pAb < 0.05 && $23 >= 2 * $22) || $6 > 0) { r = 3; name = "carried" }
        else if ((st > 0 && pSt < 0.05) || (sr > 0 && pSr < 0.05)) { r = 2; name = "loading" }
        else if (dy > 0 && pDy < 0.05) { r = 1; name = "slowed" }
        else { r = 0; name = "free" }
        printf "%.4g %s %s %s %s %.4f %d %s", Dd, $2, $3, $4, $5, x, r, name
        for (i = 7; i <= 21; i++) printf(i % 3 == 1 ? " %.4g" : " %.3g", $i)
        printf " %.4g %.4g %s %s %s %s\n", $22, $23, $6, $24, $25, $26
    }'
} > "$out" || exit 1
cat "$out"

if command -v gnuplot > /dev/null; then
    gnuplot -e "table='$out'; out='${out%.dat}.png'" "$here/regimeMap.gp" > "${out%.dat}.log" 2>&1 &&
        echo "plot: ${out%.dat}.png" || echo "the plot failed: see ${out%.dat}.log" >&2
fi
