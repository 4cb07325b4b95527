#!/usr/bin/env bash
# The dam-break validation: runs a copy of tutorials/damBreak and checks the
# results against Martin & Moyce (1952) and Shao & Gotoh's pressure findings.
#
#   damBreak.sh run   SOURCE_DIR BIN_DIR WORK_DIR full|fast
#       copies the tutorial (and etc/RunFunctions, and the sphSchemes presets
#       etc/caseDicts that its system/sphSchemes includes) to WORK_DIR and
#       runs its Allrun with BIN_DIR's programs; fast: dx = 0.05 m (800 fluid
#       particles) to t = 0.6928 s (Martin & Moyce's T = 3.07).
#   damBreak.sh runTutorial SOURCE_DIR BIN_DIR WORK_DIR TUTORIAL
#       copies tutorials/TUTORIAL as it is (with RunFunctions, bashrc and the
#       presets) to WORK_DIR and runs its Allrun with BIN_DIR's programs.
#   damBreak.sh runTutorialAt SOURCE_DIR BIN_DIR WORK_DIR TUTORIAL SPACING
#       the same with particleSetupDict's spacing set to SPACING (a refined
#       copy: the geometry, sensors and times are in metres and seconds).
#   damBreak.sh front CASE_DIR LO HI MEAN      |Z - Z_exp|, T <= 3, unshifted (reported) and with
#                                              the measurement's best-fit delay: in [LO, HI], mean
#                                              error after it <= MEAN
#   damBreak.sh peakPressure CASE_DIR LO HI    max p/(rho g 2a) at T = 0.35 in [LO, HI]
#   damBreak.sh hydrostatic CASE_DIR BOUND     RMS p_dynamic/(rho g a), x <= a, at T = 1.05
#                                              below BOUND and below its value at T = 0.35
#   damBreak.sh bedProbe CASE_DIR BOUND        bed probe at the back wall, every step: the 99th
#                                              percentile of |p_n - p_(n-1)| at most BOUND rho g a;
#                                              reported: how many of the largest jumps follow a
#                                              drop of the step size (log.isphFoam)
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

# copyTutorial SOURCE_DIR WORK_DIR TUTORIAL: the tutorial, cleaned, with the
# RunFunctions, bashrc and presets its Allrun needs, under WORK_DIR.
copyTutorial() {
    rm -rf "$2"
    mkdir -p "$2/tutorials" "$2/etc" || exit 1
    cp -r "$1/tutorials/$3" "$2/tutorials/" || exit 1
    cp "$1/etc/RunFunctions" "$1/etc/bashrc" "$2/etc/" || exit 1
    cp -r "$1/etc/caseDicts" "$2/etc/" || exit 1
    (cd "$2/tutorials/$3" && ./Allclean >/dev/null)
}

case "$mode" in
run)
    src=$1 bin=$2 work=$3 variant=$4
    copyTutorial "$src" "$work" damBreak
    case_dir="$work/tutorials/damBreak"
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
runTutorial)
    # Any tutorial, as it is: copied with what its Allrun needs, then run.
    src=$1 bin=$2 work=$3 tutorial=$4
    copyTutorial "$src" "$work" "$tutorial"
    export PATH="$bin:$PATH"
    "$work/tutorials/$tutorial/Allrun" || fail "Allrun of $work/tutorials/$tutorial"
    echo "ran $work/tutorials/$tutorial"
    ;;
runTutorialAt)
    src=$1 bin=$2 work=$3 tutorial=$4 spacing=$5
    copyTutorial "$src" "$work" "$tutorial"
    case="$work/tutorials/$tutorial"
    sed -i "s/^spacing .*/spacing             $spacing;/" "$case/system/particleSetupDict"
    grep -q "^spacing             $spacing;" "$case/system/particleSetupDict" ||
        fail "no spacing line in $case/system/particleSetupDict"
    export PATH="$bin:$PATH"
    "$case/Allrun" || fail "Allrun of $case"
    grep -A4 '^Particles' "$case/log.particleSetup"
    grep 'time per step' "$case/log.isphFoam"
    echo "ran $case at spacing $spacing"
    ;;
front)
    # Both comparisons: without a time shift (reported; an instantaneous
    # release leads the experiment's gate, so it has no bound), and with the
    # measurement delayed by its best fit, whose delay must lie in
    # [DELAY_LO, DELAY_HI] in T with a mean error after it at most MEAN.
    errors="$1/postProcessing/sampleLeadingEdge/leadingEdgeErrors.dat"
    line=$(awk '$1 == "T<=3" && $2 == "all"' "$errors")
    [ -n "$line" ] || fail "no T<=3 line in leadingEdgeErrors.dat"
    read -r _ _ n mean max <<<"$line"
    echo "front, Martin & Moyce points with T <= 3, no time shift: $n points, mean |dZ| = $mean, max |dZ| = $max"
    [ "$n" -ge 9 ] || fail "only $n of the 9 reference points with T <= 3 in the simulated range"
    delay=$(awk '/^# with the best delay of the measurement/ { print $9; exit }' "$errors")
    line=$(awk '$1 == "delayedT<=3" && $2 == "all"' "$errors")
    [ -n "$delay" ] && [ -n "$line" ] || fail "no delayed comparison in leadingEdgeErrors.dat"
    read -r _ _ dn dmean dmax <<<"$line"
    echo "front, measurement delayed by its best fit dT = $delay (bounds $2 .. $3): $dn points, mean |dZ| = $dmean (bound $4), max |dZ| = $dmax"
    awk -v d="$delay" -v m="$dmean" -v lo="$2" -v hi="$3" -v bm="$4" \
        'BEGIN { exit !(d >= lo && d <= hi && m <= bm) }' ||
        fail "best-fit delay $delay (in [$2, $3] wanted), mean error after it $dmean (<= $4 wanted)"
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
bedProbe)
    # The back-wall bed corner's probe, sampled every step
    # (postProcessing/bedProbe/<start>/p): the 99th percentile of
    # |p_n - p_(n-1)|/(rho g a) over the steps after t = 0 at most BOUND.
    result=$(awk 'FNR == 1 { prev = "" } !/^#/ { if (prev != "" && $1 > 0) { d = $2 - prev; if (d < 0) d = -d; print d / (1000 * 9.81 * 1) } prev = $2 }' \
        "$1"/postProcessing/bedProbe/*/p | sort -g | awk '{ v[NR] = $1 } END { k = int(0.99 * (NR - 1)) + 1; print v[k], v[int(0.5 * (NR - 1)) + 1], NR }')
    read -r p99 median n <<<"$result"
    echo "bed probe at the back wall, $n steps: step-to-step |dp| 99th percentile $p99 rho g a (bound $2), median $median"
    # Reported, no bound: how many of the 20 largest jumps come on a step
    # whose size fell by more than 1 % from the last (the write schedule's
    # re-plan: n steps to the next write become n + 1) or on the two after it
    # (the probe file's first line is t = 0, so its line k is step k).  The pressure of the
    # mixed source rings after such a drop; that of the density-invariant
    # source jumps without one.
    if [ -f "$1/log.isphFoam" ]; then
        python3 - "$1" <<'PY'
import glob, re, sys
case = sys.argv[1]
steps = []
for line in open(case + "/log.isphFoam"):
    m = re.match(r"deltaT = (\S+)", line)
    if m:
        steps.append(float(m.group(1)))
p = []
for f in sorted(glob.glob(case + "/postProcessing/bedProbe/*/p")):
    p += [float(l.split()[1]) for l in open(f) if l.strip() and not l.startswith("#")]
n = min(len(steps), len(p))
jumps = sorted(range(2, n), key=lambda k: -abs(p[k] - p[k - 1]))[:20]
drops = [k for k in range(1, n) if steps[k] < 0.99 * steps[k - 1]]
near = set(d + i for d in drops for i in (1, 2, 3))  # probe line d + 1 is the step of steps[d]
after = sum(1 for k in jumps if k in near)
print("bed probe: %d of the %d largest jumps on or within 2 steps after one of the %d "
      "step-size drops of more than 1 %% (by chance: %.1f)"
      % (after, len(jumps), len(drops), len(jumps) * len(near & set(range(2, n))) / max(1, n - 2)))
PY
    fi
    awk -v m="$p99" -v b="$2" 'BEGIN { exit !(m <= b) }' || fail "bed probe jumps: 99th percentile $p99 rho g a (<= $2 wanted)"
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
