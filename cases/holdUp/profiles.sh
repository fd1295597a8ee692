#!/bin/bash
#------------------------------------------------------------------------------
# profiles.sh: the hold-up profiles, the fluxes through the planes and the
# residence times of the runs of Allrun (postProcessing/holdUp/0/ of each
# run: heightProfile.dat, radialProfile.dat, planeFlux.dat, residence.dat),
# per U0: each run's means over its last WINDOW seconds, then the mean over
# the replicates and its 95 % confidence interval (Student t, n - 1 dof).
#
#   ./profiles.sh [--window S] U0DIR...     e.g. ./profiles.sh U0 U2.0
#
# Writes U0DIR/heightProfile.mean.dat and U0DIR/radialProfile.mean.dat (a row
# per bin: its lower and upper edge, then mean and half-width of the interval
# of the particles at rest and moving in kg/m3 of bin, the bed's void fraction
# and the fractions of the void filled at rest and moving; profiles.gp draws
# them) and prints, in markdown, the profiles and a table of the net downward
# mass flux through each plane over the window (kg/(m2 s) of section: the sum
# of massDown - massUp of the rows in the window over section x window), the
# feed's mass flux over the same window for scale, and the residence times at
# the end of the runs. Checks each run's balance: the flux through the lowest
# plane summed over the run equals the mass exited (holdUp.dat) when no fine is
# below the bed at the end, to 1e-9 relative (reported, not an error).
#------------------------------------------------------------------------------
set -uo pipefail
window=1
while [ $# -gt 0 ]; do
    case "$1" in
    --window) window="$2"; shift 2 ;;
    -h | --help) sed -n '2,22p' "$0"; exit 0 ;;
    *) break ;;
    esac
done
[ $# -ge 1 ] || { echo "usage: profiles.sh [--window S] U0DIR..." >&2; exit 2; }

# tValue n: Student t(0.975, n - 1)
tValue()
{
    awk -v n="$1" 'BEGIN { split("12.706 4.303 3.182 2.776 2.571 2.447 2.365 2.306 2.262", t, " ")
        print (n >= 2 && n <= 10) ? t[n - 1] : (n > 10 ? 1.96 : "nan") }'
}

# meanProfile file...: the per-bin means over each file's blocks in the
# window, then over the files (mean, half-width of the interval)
meanProfile()
{
    local t="$1"; shift
    awk -v w="$window" -v tq="$t" '
        FNR == 1 { f++; tEnd[f] = 0 }
        /^#/ || NF == 0 { next }
        { row[f, FNR] = $0; last[f] = FNR; if ($1 > tEnd[f]) tEnd[f] = $1 }
        END {
            nf = f
            for (f = 1; f <= nf; f++) {
                for (r = 1; r <= last[f]; r++) {
                    if (!((f, r) in row)) continue
                    split(row[f, r], c, " ")
                    if (c[1] < tEnd[f] - w - 1e-9) continue
                    k = c[2]; if (k > kMax) kMax = k
                    lo[k] = c[3]; hi[k] = c[4]; n[f, k]++
                    for (j = 9; j <= 13; j++) s[f, k, j] += c[j]
                }
            }
            for (k = 0; k <= kMax; k++) {
                printf "%s %s", lo[k], hi[k]
                for (j = 9; j <= 13; j++) {
                    m = 0; q = 0
                    for (f = 1; f <= nf; f++) { x[f] = s[f, k, j] / n[f, k]; m += x[f] }
                    m /= nf
                    for (f = 1; f <= nf; f++) q += (x[f] - m)^2
                    half = nf > 1 ? tq * sqrt(q / (nf - 1) / nf) : 0
                    printf " %.6g %.3g", m, half
                }
                printf "\n"
            }
        }' "$@"
}

summary=""
for dir in "$@"; do
    runs=("$dir"/run*/postProcessing/holdUp/0)
    [ -f "${runs[0]}/heightProfile.dat" ] || { echo "no runs with heightProfile.dat in $dir" >&2; exit 1; }
    n=${#runs[@]}
    t=$(tValue "$n")
    u0=$(basename "$dir"); u0=${u0#U}
    header="# U0 = $u0 m/s, $n runs, the last $window s of each: per bin its edges [m], then mean and 95 % half-width of holdUpAtRest[kg/m3] holdUpMoving[kg/m3] voidFraction atRestOfVoid movingOfVoid"
    { echo "$header"; meanProfile "$t" "${runs[@]/%//heightProfile.dat}"; } > "$dir/heightProfile.mean.dat"
    if [ -f "${runs[0]}/radialProfile.dat" ]; then
        { echo "$header"; meanProfile "$t" "${runs[@]/%//radialProfile.dat}"; } > "$dir/radialProfile.mean.dat"
    fi
    echo "### U0 = $u0 m/s ($n runs, the last $window s)"
    echo ""
    for kind in height radial; do
        f="$dir/${kind}Profile.mean.dat"
        [ -f "$f" ] || continue
        [ "$kind" = height ] && edge="z [m]" || edge="r [m]"
        echo "| $edge | at rest [kg/m3] | moving [kg/m3] | void fraction | void filled at rest | moving |"
        echo "|---|---|---|---|---|---|"
        awk '!/^#/ { printf "| %s-%s | %.3f [%.3f, %.3f] | %.3f [%.3f, %.3f] | %.3f | %.2e | %.2e |\n", $1, $2, $3, $3 - $4, $3 + $4, $5, $5 - $6, $5 + $6, $7, $9, $11 }' "$f"
        echo ""
    done

    # fluxes over the window, the feed's for scale, the residence at the
    # end; the column's section from the case's radius (constant/geometry)
    row=$(for r in "${runs[@]}"; do
        R=$(awk '/^_R[ \t]/ { gsub(";", ""); print $2 }' "$r/../../../constant/geometry")
        awk -v w="$window" -v A="$(awk -v R="$R" 'BEGIN { print atan2(0, -1) * R * R }')" '
            FNR == 1 { f++ }
            /^#/ || NF == 0 { next }
            f == 1 {
                tEnd = $1; exited = $9; below = $8; fedEnd = $2
                if ($4 > 0) m1 = $11 / $4
                t[FNR] = $1; fed[FNR] = $2
                next
            }
            f == 2 {
                np = (NF - 2) / 5
                for (k = 1; k <= np; k++) {
                    c = 3 + 5 * (k - 1); d = $(c + 2) - $(c + 3); all[k] += d
                    if ($1 > tEnd - w + 1e-9) net[k] += d
                }
                next
            }
            { res = $0 }
            END {
                for (r in t) if (t[r] >= tEnd - w - 1e-9 && (t0 == "" || t[r] < t0)) { t0 = t[r]; fed0 = fed[r] }
                line = ""
                for (k = 1; k <= np; k++) line = line " " net[k] / (A * w)
                split(res, q, " ")
                e = all[np] - (exited + below) * m1; if (e < 0) e = -e
                printf "%s %s %s %s %s %s %s %s %s\n", line, (fedEnd - fed0) * m1 / (A * (tEnd - t0)), q[2], q[4], q[5], q[7], q[8], q[9], (e <= 1e-9 * all[np]) ? 1 : 0
            }' "$r/holdUp.dat" "$r/planeFlux.dat" "$r/residence.dat"
    done)
    summary+="$u0 $n $t"$'\n'"$row"$'\n'
done

# the summary: a row per U0, mean +- half-width over the runs
echo "| U0 [m/s] | net down, planes 1, 2, 3 [kg/(m2 s)] | fed [kg/(m2 s)] | passed | residence mean [s] | sd [s] | q10 [s] | q50 [s] | q90 [s] | bottom balance exact |"
echo "|---|---|---|---|---|---|---|---|---|---|"
echo "$summary" | awk '
    NF == 3 { if (u0 != "") out(); u0 = $1; n = $2; t = $3; nr = 0; next }
    NF > 3 { nr++; nc = NF; for (j = 1; j <= NF; j++) v[nr, j] = $j }
    function ci(j,   m, q, r, h) { m = 0; q = 0; for (r = 1; r <= nr; r++) m += v[r, j]; m /= nr
        for (r = 1; r <= nr; r++) q += (v[r, j] - m)^2
        h = nr > 1 ? t * sqrt(q / (nr - 1) / nr) : 0
        return sprintf("%.4g [%.4g, %.4g]", m, m - h, m + h) }
    function out(   j, s, ok, r) { np = nc - 8; s = ci(1); for (j = 2; j <= np; j++) s = s ", " ci(j)
        ok = 0; for (r = 1; r <= nr; r++) ok += v[r, nc]
        printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s | %d of %d |\n", u0, s, ci(np + 1), ci(np + 2), ci(np + 3), ci(np + 4), ci(np + 5), ci(np + 6), ci(np + 7), ok, nr }
    END { if (u0 != "") out() }'
