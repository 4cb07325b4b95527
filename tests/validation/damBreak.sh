#!/usr/bin/env bash
# The dam-break validation: runs a copy of tutorials/damBreak and checks the
# results against Martin & Moyce (1952) and Shao & Gotoh's pressure findings.
#
#   damBreak.sh run   SOURCE_DIR BIN_DIR WORK_DIR full|fast
#       copies the tutorial (and etc/RunFunctions, and the sphSchemes presets
#       etc/caseDicts that its system/sphSchemes includes) to WORK_DIR and
#       runs its Allrun with BIN_DIR's programs; fast: dx = 0.05 m (800 fluid
#       particles) to t = 0.6928 s (Martin & Moyce's T = 3.07).
#   damBreak.sh front CASE_DIR MEAN MAX        mean and max |Z - Z_exp|, T <= 3
#   damBreak.sh peakPressure CASE_DIR LO HI    max p/(rho g 2a) at T = 0.35 in [LO, HI]
#   damBreak.sh hydrostatic CASE_DIR BOUND     RMS p_dynamic/(rho g a), x <= a, at T = 1.05
#                                              below BOUND and below its value at T = 0.35
#   damBreak.sh bedOscillation CASE_DIR BOUND  bed probe at the back wall: no written value
#                                              further than BOUND (in rho g a) from the mean
#                                              of its two neighbours
#   damBreak.sh fieldsKept CASE_DIR            dynamicPressure re-run on a time changes nothing
# Each check prints the measured numbers and exits 1 when they miss.
set -u
mode=$1
shift

fail() { echo "FAILED: $*"; exit 1; }

# The summary.dat row (paper T in column 2) nearest to T.
summaryRow() {
    awk -v T="$2" '!/^#/ { d = $2 - T; if (d < 0) d = -d; if (best == "" || d < bd) { bd = d; best = $0 } }
                   END { print best }' "$1/postProcessing/dynamicPressure/summary.dat"
}

case "$mode" in
run)
    src=$1 bin=$2 work=$3 variant=$4
    rm -rf "$work"
    mkdir -p "$work/tutorials" "$work/etc" || exit 1
    cp -r "$src/tutorials/damBreak" "$work/tutorials/" || exit 1
    cp "$src/etc/RunFunctions" "$work/etc/" || exit 1
    cp -r "$src/etc/caseDicts" "$work/etc/" || exit 1
    case_dir="$work/tutorials/damBreak"
    (cd "$case_dir" && ./Allclean >/dev/null)
    if [ "$variant" = fast ]; then
        sed -i 's/^spacing .*/spacing             0.05;/' "$case_dir/system/particleSetupDict"
        sed -i 's/^endTime .*/endTime         0.69282768;/' "$case_dir/system/controlDict"
    fi
    export PATH="$bin:$PATH"
    "$case_dir/Allrun" || fail "Allrun of $case_dir"
    for f in postProcessing/sampleLeadingEdge/leadingEdge.dat \
             postProcessing/sampleLeadingEdge/leadingEdgeComparison.dat \
             postProcessing/dynamicPressure/summary.dat; do
        [ -s "$case_dir/$f" ] || fail "no $f"
    done
    ls "$case_dir"/postProcessing/sampleSurface/*/surface.dat >/dev/null || fail "no surface profiles"
    if command -v gnuplot >/dev/null 2>&1; then
        [ -s "$case_dir/postProcessing/damBreakFront.png" ] || fail "no Fig. 1"
        [ -s "$case_dir/postProcessing/damBreakPressure.png" ] || fail "no Fig. 2"
    fi
    echo "ran $case_dir"
    ;;
front)
    line=$(awk '$1 == "T<=3" && $2 == "all"' "$1/postProcessing/sampleLeadingEdge/leadingEdgeErrors.dat")
    [ -n "$line" ] || fail "no T<=3 line in leadingEdgeErrors.dat"
    read -r _ _ n mean max <<<"$line"
    echo "front, Martin & Moyce points with T <= 3: $n points, mean |dZ| = $mean (bound $2), max |dZ| = $max (bound $3)"
    [ "$n" -ge 9 ] || fail "only $n of the 9 reference points with T <= 3 in the simulated range"
    awk -v m="$mean" -v x="$max" -v bm="$2" -v bx="$3" 'BEGIN { exit !(m < bm && x < bx) }' ||
        fail "front error mean $mean (< $2 wanted), max $max (< $3 wanted)"
    ;;
peakPressure)
    row=$(summaryRow "$1" 0.35)
    read -r t T pmax pmaxr _ <<<"$row"
    ratio=$(awk -v r="$pmaxr" 'BEGIN { print r / 2 }')
    echo "T = $T (t = $t s): max p = $pmax Pa = $pmaxr rho g a = $ratio of the initial hydrostatic maximum rho g 2a (bounds $2 .. $3)"
    awk -v r="$ratio" -v lo="$2" -v hi="$3" 'BEGIN { exit !(r >= lo && r <= hi) }' ||
        fail "max p/(rho g 2a) = $ratio outside [$2, $3]"
    ;;
hydrostatic)
    early=$(summaryRow "$1" 0.35 | awk '{ print $10 }')
    row=$(summaryRow "$1" 1.05)
    late=$(awk '{ print $10 }' <<<"$row")
    lateAll=$(awk '{ print $9 }' <<<"$row")
    echo "RMS p_dynamic/(rho g a) over the fluid with x <= a: $early at T = 0.35, $late at T = $(awk '{ print $2 }' <<<"$row") (bound $2; all fluid: $lateAll)"
    awk -v e="$early" -v l="$late" -v b="$2" 'BEGIN { exit !(l < b && l < e) }' ||
        fail "RMS p_dynamic/(rho g a) at T = 1.05 is $late (< $2 and < $early wanted)"
    ;;
bedOscillation)
    # Written times after t = 0 (t = 0 is particleSetup's hydrostatic start,
    # not a solver state).  The end of the run is left out of the middle
    # points naturally (it has one neighbour).
    result=$(awk '!/^#/ && $1 > 0 { n++; t[n] = $2; p[n] = $11 }
        END { m = 0; for (k = 2; k < n; k++) { d = p[k] - 0.5 * (p[k - 1] + p[k + 1]); if (d < 0) d = -d;
              if (d > m) { m = d; at = t[k] } } print m, at, n }' "$1/postProcessing/dynamicPressure/summary.dat")
    read -r m at n <<<"$result"
    echo "bed probe at the back wall, $n written times: largest |p_k - (p_k-1 + p_k+1)/2| = $m rho g a at T = $at (bound $2)"
    awk -v m="$m" -v b="$2" 'BEGIN { exit !(m < b) }' || fail "bed pressure oscillation $m rho g a (< $2 wanted)"
    ;;
fieldsKept)
    # On a scratch copy of one written time (so that the case's own
    # summary.dat, which the other checks read, is left alone).
    case_dir=$1
    time=$(ls -d "$case_dir"/[0-9]* | xargs -n1 basename | sort -g | sed -n 5p)
    scratch="$case_dir/postProcessing/fieldsKept"
    rm -rf "$scratch"
    mkdir -p "$scratch" || exit 1
    cp -r "$case_dir/system" "$case_dir/constant" "$case_dir/$time" "$scratch/" || exit 1
    "$BIN_DIR/particlesToCsv" -case "$scratch" -time "$time" >/dev/null || fail "particlesToCsv"
    mv "$scratch/postProcessing/particlesToCsv/$time.csv" "$scratch/before.csv"
    "$BIN_DIR/dynamicPressure" -case "$scratch" -time "$time" >/dev/null || fail "dynamicPressure"
    "$BIN_DIR/particlesToCsv" -case "$scratch" -time "$time" >/dev/null || fail "particlesToCsv"
    mv "$scratch/postProcessing/particlesToCsv/$time.csv" "$scratch/after.csv"
    head -1 "$scratch/before.csv" | grep -q 'p_dynamic_rga' || fail "time $time has no p_dynamic_rga"
    cmp -s "$scratch/before.csv" "$scratch/after.csv" ||
        fail "re-running dynamicPressure on $time changed the particle file"
    echo "time $time: every array identical after a re-run of dynamicPressure ($(head -1 "$scratch/before.csv"))"
    ;;
*)
    fail "unknown mode $mode"
    ;;
esac
