#!/bin/bash
#------------------------------------------------------------------------------
# Part 2 of the coupling-accuracy study (sourced by Allrun): the percolation
# statistics of cases/counterCurrent (the full column, D/d = 14, 500 fines,
# frozen bed) with the gas at one superficial velocity U0, against
#   - the coupling interval N (DEM steps per gas step) at the same DEM step:
#     deltaT = N x 1 ms / 130, so the DEM step stays the one the case derived with 1 ms
#     (1 ms / 130 = 7.69e-6 s, 0.1995 x the fines' Rayleigh time) and only
#     how often the gas and the gas forces are updated changes; N divides
#     650, so the sampling interval (5 ms) and the write interval (0.25 s)
#     stay whole numbers of gas steps. N = 130 (deltaT 1 ms) was the
#     default of the case when this study was made; after it, the case's
#     deltaT is 5 ms (its derived N is then 649: a DEM step 0.15% longer);
#   - the gas cell size, at N = 130: the O-grid of the case with other cell
#     counts (constant/geometry: _nI across the inner square, _nR from it to
#     the wall, _nZ along the axis). Its size is quoted as the edge of the
#     cube of the mean cell volume, (V/cells)^(1/3), in D = 10 mm.
# Each point: the replicates 1..R with the seeds of cases/counterCurrent's
# Allrun (packing k, fines 1000 + k), so that every point has the same three
# packings and releases (the settling does not depend on the gas).
#------------------------------------------------------------------------------

columnCase="$top/cases/counterCurrent"
columnU0="${COUPLINGACCURACY_U0:-1.5}"
columnReplicates="${COUPLINGACCURACY_REPLICATES:-3}"
columnIntervals="${COUPLINGACCURACY_INTERVALS:-26 65 130 325 650}"
# meshes: nI-nR-nZ (4-3-16 is the case's)
columnMeshes="${COUPLINGACCURACY_MESHES:-7-4-24 4-3-16 3-2-12 2-2-8}"
# extra points "couplingInterval:mesh[:divisions] ..." (the cheapest of the
# two series combined; the centre void fraction, divisions 1)
columnExtra="${COUPLINGACCURACY_EXTRA:-650:3-2-12 650:2-2-8 130:4-3-16:1 130:2-2-8:1}"
columnDefaultMesh=4-3-16
columnDefaultInterval=130

# columnDir couplingInterval mesh k [divisions]
columnDir()
{
    local div=""
    [ -n "${4:-}" ] && [ "$4" != 5 ] && div="_div$4"
    echo "runs/column/U$columnU0/ci$1_mesh$2$div/rep$3"
}

# cellSize mesh: (V/cells)^(1/3) / D of the O-grid (R 0.075, height 0.24)
cellSize()
{
    echo "$1" | awk -F- '{
        n = ($1 * $1 + 4 * $1 * $2) * $3
        printf "%.2f\n", (atan2(0, -1) * 0.075^2 * 0.24 / n)^(1 / 3) / 0.01 }'
}

# setUpColumn dir k couplingInterval mesh [divisions]
setUpColumn()
{
    local dir="$1" k="$2" ci="$3" mesh="$4" div="${5:-5}" nI nR nZ dt wi
    IFS=- read -r nI nR nZ <<< "$mesh"
    rm -rf "$dir"
    mkdir -p "$dir"
    cp -r "$columnCase"/0 "$columnCase"/constant "$columnCase"/system "$dir/" || return 1
    rm -rf "$dir/constant/polyMesh" "$dir/0/dem" "$dir/constant/constantForce"
    foamDictionary -entry _packingSeed -set "$k" "$dir/constant/seeds" > /dev/null &&
    foamDictionary -entry _finesSeed -set "$((1000 + k))" "$dir/constant/seeds" > /dev/null ||
        { echo "cannot set the seeds of $dir (foamDictionary)" >&2; return 1; }
    dt=$(awk -v n="$ci" 'BEGIN { printf "%.10g", n * 1e-3 / 130 }')
    wi=$((32500 / ci))
    [ $((650 % ci)) -eq 0 ] || { echo "couplingInterval $ci does not divide 650" >&2; return 1; }
    sed -i "s/^_U0  *[^;]*;/_U0             $columnU0;/" "$dir/0/U"
    grep -q "^_U0  *$columnU0;" "$dir/0/U" || { echo "cannot set _U0 in $dir/0/U" >&2; return 1; }
    sed -i "s/^\( *couplingInterval  *\)[0-9]*;/\1$ci;/" "$dir/constant/demProperties"
    grep -q "^ *couplingInterval  *$ci;" "$dir/constant/demProperties" ||
        { echo "cannot set couplingInterval in $dir" >&2; return 1; }
    sed -i "s/^\( *divisions  *\)[0-9]*;/\1$div;/" "$dir/constant/demProperties"
    grep -q "^ *divisions  *$div;" "$dir/constant/demProperties" ||
        { echo "cannot set divisions in $dir" >&2; return 1; }
    sed -i -e "s/^deltaT  .*/deltaT          $dt;/" -e "s/^writeInterval  .*/writeInterval   $wi;/" \
        "$dir/system/controlDict"
    grep -q "^deltaT  *$dt;" "$dir/system/controlDict" && grep -q "^writeInterval  *$wi;" "$dir/system/controlDict" ||
        { echo "cannot set deltaT, writeInterval in $dir" >&2; return 1; }
    sed -i -e "s/^_nI  .*/_nI             $nI;/" -e "s/^_nR  .*/_nR             $nR;/" \
        -e "s/^_nZ  .*/_nZ             $nZ;/" "$dir/constant/geometry"
    grep -q "^_nI  *$nI;" "$dir/constant/geometry" && grep -q "^_nR  *$nR;" "$dir/constant/geometry" &&
        grep -q "^_nZ  *$nZ;" "$dir/constant/geometry" ||
        { echo "cannot set the mesh in $dir/constant/geometry" >&2; return 1; }
}

# the points of the study: "couplingInterval mesh divisions", the default one once
columnPoints()
{
    local ci mesh p
    for ci in $columnIntervals; do echo "$ci $columnDefaultMesh 5"; done
    for mesh in $columnMeshes; do
        [ "$mesh" = "$columnDefaultMesh" ] && [[ " $columnIntervals " == *" $columnDefaultInterval "* ]] && continue
        echo "$columnDefaultInterval $mesh 5"
    done
    for p in $columnExtra; do echo "$p:5" | awk -F: '{ print $1, $2, $3 }'; done
}

runColumn()
{
    local todo=() ci mesh div k dir
    # replicate by replicate
    for k in $(seq 1 "$columnReplicates"); do
        while read -r ci mesh div; do
            dir=$(columnDir "$ci" "$mesh" "$k" "$div")
            ended "$dir" && { echo "$dir: already run"; continue; }
            setUpColumn "$dir" "$k" "$ci" "$mesh" "$div" || return 1
            todo+=("$dir")
        done < <(columnPoints)
    done
    [ "${#todo[@]}" -eq 0 ] || runAll "${todo[@]}"
}

# meanFe dir: the mean of fines:fe over the gas steps with fines in the mesh
meanFe()
{
    awk -F '\t' '
        /^# time/ { for (i = 1; i <= NF; i++) if ($i == "fines:fe") c = i; next }
        /^#/ { next }
        c && $(c - 3) > 0 { s += $c; n++ }
        END { if (n) printf "%.6g\n", s / n; else print "nan" }' \
        "$1"/postProcessing/groupForces/0/groupForces.dat
}

# cpuTime dir: the solver's last ExecutionTime (CPU s), the cost free of the machine's load
cpuTime()
{
    awk '/^ExecutionTime/ { t = $3 } END { print t }' "$1/log.percolationFoam"
}

# bedDp dir: the mean pressure drop without the gas head (inlet - outlet,
# postProcessing/pressureDrop) over 0.5 to 1 s: the gas through the bed
bedDp()
{
    awk '!/^#/ && $1 >= 0.5 - 1e-9 && $1 <= 1 + 1e-9 { s += $5; n++ } END { if (n) printf "%.2f\n", s / n; else print "nan" }' \
        "$1"/postProcessing/pressureDrop/0/pressureDrop.dat
}

# meanSd values...: "mean sd" (sample sd)
meanSd()
{
    echo "$@" | awk '{ s = 0; for (i = 1; i <= NF; i++) s += $i; m = s / NF; ss = 0
                       for (i = 1; i <= NF; i++) ss += ($i - m)^2
                       printf "%.4g %.2g\n", m, (NF > 1) ? sqrt(ss / (NF - 1)) : 0 }'
}

# statsColumn: percolationStats of each point, postProcessing/column/table.dat
statsColumn()
{
    local out="postProcessing/column/U$columnU0" ci mesh div k dir name dirs fes walls cpus dps row demStep
    mkdir -p "$out"
    command -v percolationStats > /dev/null ||
        { echo "percolationStats missing (build/utilities: run ./Allwmake)" >&2; return 1; }
    {
        echo "# Counter-current percolation at U0 = $columnU0 m/s (cases/couplingAccuracy, column.sh):"
        echo "# mean and sample sd over the replicates (percolationStats, group fines)"
        echo "# 1:couplingInterval 2:mesh 3:cellSize[D] 4:cells 5:deltaT[s] 6:nRuns 7:vp[m/s] 8:vp_sd 9:Dperp[m2/s] 10:Dperp_sd 11:Dpar[m2/s] 12:Dpar_sd 13:tMean[s] 14:tMean_sd 15:exited 16:exited_sd 17:fe 18:fe_sd 19:wallTime[s] 20:wallTime_sd 21:cpuTime[s] 22:cpuTime_sd 23:demStep[s] (the logs' DEM time step, the same in every replicate) 24:dp[Pa] 25:dp_sd (pressure drop without the gas head, mean over 0.5-1 s) 26:divisions"
        while read -r ci mesh div; do
            dirs=()
            fes=""
            walls=""
            cpus=""
            dps=""
            for k in $(seq 1 "$columnReplicates"); do
                dir=$(columnDir "$ci" "$mesh" "$k" "$div")
                ended "$dir" || continue
                dirs+=("$dir")
                fes="$fes $(meanFe "$dir")"
                walls="$walls $(cat "$dir/wallTime")"
                cpus="$cpus $(cpuTime "$dir")"
                dps="$dps $(bedDp "$dir")"
            done
            [ "${#dirs[@]}" -gt 0 ] || continue
            demStep=$(for dir in "${dirs[@]}"; do
                          awk '/^DEM time step of the run/ { print $7; exit }' "$dir/log.percolationFoam"
                      done | sort -u)
            [ "$(echo "$demStep" | wc -l)" -eq 1 ] || demStep=differs
            name=$(basename "$(dirname "$(columnDir "$ci" "$mesh" 1 "$div")")")
            rm -rf "$out/$name"
            percolationStats --out "$out/$name" --group fines --label "$name" \
                "${dirs[@]}" > "$out/log.$name" 2>&1 ||
                { echo "percolationStats failed: see $out/log.$name" >&2; return 1; }
            row=$(awk '
                /^# 1:/ { for (i = 2; i <= NF; i++) { split($i, a, ":"); n = a[2]; sub(/\[.*/, "", n); col[n] = a[1] } next }
                /^#/ { next }
                { print $col["nRuns"], $col["vpSlopeMean"], $col["vpSlopeSd"], $col["DperpMean"], $col["DperpSd"],
                        $col["DparMean"], $col["DparSd"], $col["tMeanMean"], $col["tMeanSd"],
                        $col["exitedFractionMean"], $col["exitedFractionSd"]; exit }' "$out/$name/summary.dat")
            echo "$ci $mesh $(cellSize "$mesh") $(echo "$mesh" | awk -F- '{ print ($1 * $1 + 4 * $1 * $2) * $3 }') $(awk -v n="$ci" 'BEGIN { printf "%.4g", n * 1e-3 / 130 }') $row $(meanSd $fes) $(meanSd $walls) $(meanSd $cpus) $demStep $(meanSd $dps) $div"
        done < <(columnPoints)
    } > "$out/table.dat"
    column -t "$out/table.dat" | sed 's/^/  /'
}

#------------------------------------------------------------------------------
# Part 2b: near hold-up (U0 2.4 m/s, replicates 1-3, the first second only):
# the coupling interval where the gas holds the fines at the bed top and
# the Courant number is highest (about 2.5 at deltaT 5 ms). (A fine's drag
# held over a gas step is an explicit update, stable for deltaT < 2 tau,
# tau = m / (dF/du) its linearised relaxation time: with Schiller-Naumann
# 0.86 s at a slip of 1 m/s, 0.52 s at 2.4 m/s, 0.33 s at 5 m/s for
# d = 0.714 mm glass in air, far above any gas step here.) Measures over 0.5-1 s:
# the fines' mean f_e, their mean height and, in the last .vtp, their rms
# speed and the count above the bed top.
holdupU0="${COUPLINGACCURACY_HOLDUP_U0:-2.4}"
holdupIntervals="${COUPLINGACCURACY_HOLDUP_INTERVALS:-26 130 325 650}"
holdupReplicates="${COUPLINGACCURACY_HOLDUP_REPLICATES:-3}"

# holdupDir couplingInterval k
holdupDir()
{
    echo "runs/holdup/U$holdupU0/ci$1/rep$2"
}

runHoldup()
{
    local todo=() ci dir k saved="$columnU0"
    columnU0="$holdupU0"
    for k in $(seq 1 "$holdupReplicates"); do
        for ci in $holdupIntervals; do
            dir=$(holdupDir "$ci" "$k")
            ended "$dir" && { echo "$dir: already run"; continue; }
            setUpColumn "$dir" "$k" "$ci" "$columnDefaultMesh" || { columnU0="$saved"; return 1; }
            sed -i "s/^endTime  .*/endTime         1;/" "$dir/system/controlDict"
            todo+=("$dir")
        done
    done
    columnU0="$saved"
    [ "${#todo[@]}" -eq 0 ] || runAll "${todo[@]}"
}

tableHoldup()
{
    local out="postProcessing/holdup/U$holdupU0" ci dir vtp k
    mkdir -p "$out"
    {
        echo "# Near hold-up: U0 = $holdupU0 m/s, 0 to 1 s (cases/couplingAccuracy, column.sh), one row per run"
        echo "# 1:couplingInterval 2:deltaT[s] 3:fe (mean over 0.5-1 s) 4:fe_min 5:fe_max (over the gas steps of 0.5-1 s) 6:meanZ[m] (0.5-1 s) 7:finesLeft 8:rmsSpeed[m/s] 9:above (fines above z = 0.155 m; both in the .vtp at 1 s) 10:dp[Pa] 11:cpuTime[s] 12:replicate"
        for k in $(seq 1 "$holdupReplicates"); do
        for ci in $holdupIntervals; do
            dir=$(holdupDir "$ci" "$k")
            ended "$dir" || continue
            vtp="$dir/VTK/$(sed -n 's/.*file="\([^"]*\)".*/\1/p' "$dir/VTK/particles.pvd" | tail -n 1)"
            printf '%s %s %s %s %s\n' "$ci" "$(awk -v n="$ci" 'BEGIN { printf "%.4g", n * 1e-3 / 130 }')" \
                "$(awk -F '\t' '/^# time/ { for (i = 1; i <= NF; i++) if ($i == "fines:fe") c = i; next }
                      /^#/ { next }
                      $1 >= 0.5 && $1 <= 1 + 1e-9 && $(c - 3) > 0 { s += $c; n++; if (n == 1 || $c < lo) lo = $c; if (n == 1 || $c > hi) hi = $c }
                      END { printf "%.4f %.4f %.4f", s / n, lo, hi }' "$dir/postProcessing/groupForces/0/groupForces.dat")" \
                "$(awk '!/^#/ && $1 >= 0.5 && $1 <= 1 + 1e-9 { s += $4; n++ } END { printf "%.5f", s / n }' "$dir/postProcessing/percolation/0/samples.dat")" \
                "$(paste -d ' ' <(vtpValues "$vtp" group) <(vtpValues "$vtp" Points) <(vtpValues "$vtp" velocity) |
                   awk '$1 == 1 { n++; s += $5^2 + $6^2 + $7^2; if ($4 > 0.155) a++ } END { printf "%d %.4f %d", n, sqrt(s / n), a }') $(bedDp "$dir") $(cpuTime "$dir") $k"
        done
        done
    } > "$out/table.dat"
    column -t "$out/table.dat" | sed 's/^/  /'
}

# vtpValues vtp name: the values of a DataArray, one line per particle
vtpValues()
{
    awk -v name="$2" '
        /<DataArray/ { inside = ($0 ~ "Name=\"" name "\""); next }
        /<\/DataArray>/ { inside = 0; next }
        inside { print }' "$1"
}
