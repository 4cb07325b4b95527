#!/usr/bin/env bash
# Install.DamBreakRunsFromAnInstalledPrefix: a user's view of an install.
#   installedTutorial.sh <cmake> <build folder> <source folder>
# 1. cmake --install <build> --prefix <scratch>/prefix: the programs land in
#    <prefix>/bin, etc/ (bashrc, RunFunctions, the presets) in <prefix>/etc,
#    the tutorials' input (and no results) in <prefix>/tutorials.
# 2. <prefix>/tutorials/damBreak is copied to <scratch>/run/damBreak, outside
#    the source tree, and made coarse and short (spacing 0.05, endTime 0.1,
#    a write every 0.05).
# 3. In a clean environment (env -i, PATH the system's only):
#    - without etc/bashrc, Allrun stops at once, non-zero, saying to source
#      <tree>/etc/bashrc, and runs nothing;
#    - after . <prefix>/etc/bashrc, Allrun runs every step with the installed
#      programs, exits 0 and log.isphFoam ends with "End";
#    - Allrun again skips every step already run (OpenFOAM's runApplication)
#      and leaves the results as they are;
#    - Allclean then leaves the case as it was copied (diff -r);
#    - a failing step (particleSetup on a negative spacing) stops Allrun,
#      non-zero, naming the program, the case and the log, before isphFoam.
# The scratch folder is removed when every check passes, kept otherwise.
set -euo pipefail

cmake=$1
build=$2
source=$(cd "$3" && pwd -P)

scratch=$(mktemp -d "${TMPDIR:-/tmp}/isphInstallTest.XXXXXX")
scratch=$(cd "$scratch" && pwd -P)
passed=0
trap 'if [ "$passed" = 1 ]; then rm -rf -- "$scratch"; else echo "scratch kept for inspection: $scratch" 1>&2; fi' EXIT

fail()
{
    echo "FAIL: $*" 1>&2
    exit 1
}
# show log: its content, indented, on stderr.
show()
{
    sed 's/^/    | /' "$1" 1>&2
}

case "$scratch/" in
    "$source"/*) fail "the scratch folder $scratch is inside the source tree $source" ;;
esac

# --- 1. The install --------------------------------------------------------
prefix=$scratch/prefix
if ! "$cmake" --install "$build" --prefix "$prefix" >"$scratch/log.install" 2>&1; then
    show "$scratch/log.install"
    fail "cmake --install $build --prefix $prefix failed (the programs built?)"
fi
for f in bin/isphFoam bin/particleSetup bin/sampleLeadingEdge bin/dynamicPressure \
         bin/sampleSurface bin/particlesToCsv bin/sampleRunup \
         etc/bashrc etc/RunFunctions etc/caseDicts/sphSchemes/impactPressure \
         tutorials/damBreak/Allrun tutorials/damBreak/Allclean tutorials/damBreak/README.md \
         tutorials/damBreak/system/controlDict tutorials/damBreak/constant/g \
         tutorials/damBreak/plot/leadingEdge.gp tutorials/damBreak/validation \
         tutorials/hydrostaticTank/Allrun tutorials/solitaryWaveRunup/Allrun \
         tutorials/hydrostaticTank3D/Allrun tutorials/damBreakImpact3D/Allrun \
         tutorials/damBreakImpact3D/validation/wallPressure.py; do
    [ -e "$prefix/$f" ] || fail "the install has no $f"
done
for f in bin/isphFoam tutorials/damBreak/Allrun tutorials/damBreak/Allclean; do
    [ -x "$prefix/$f" ] || fail "$prefix/$f is not executable"
done
results=$(find "$prefix/tutorials" -mindepth 2 -maxdepth 2 \( -name 'log.*' -o -name postProcessing \
              -o -name '*.series' -o -name '*.pvd' -o -name '[0-9]*' \) -print)
[ -z "$results" ] || fail "the install holds results of a run: $results"

# --- 2. A coarse, short copy of the dam break ------------------------------
run=$scratch/run
mkdir -p "$run"
cp -r "$prefix/tutorials/damBreak" "$run/damBreak"
c=$run/damBreak
sed -i 's/^spacing[[:space:]].*/spacing             0.05;/' "$c/system/particleSetupDict"
sed -i -e 's/^endTime[[:space:]].*/endTime         0.1;/' \
       -e 's/^writeInterval[[:space:]].*/writeInterval   0.05;/' "$c/system/controlDict"
grep -q '^spacing  *0.05;' "$c/system/particleSetupDict" || fail "spacing not set in the copy"
grep -q '^endTime  *0.1;' "$c/system/controlDict" || fail "endTime not set in the copy"
grep -q '^writeInterval  *0.05;' "$c/system/controlDict" || fail "writeInterval not set in the copy"
[ ! -e "$c/../../etc/RunFunctions" ] || fail "the copy $c has an etc/RunFunctions two folders up"
cp -r "$c" "$run/damBreak.asCopied"

# A clean environment: the system's PATH only (no source tree's bin).
cleanEnv=(env -i "HOME=$scratch" "TMPDIR=$scratch" "PATH=/usr/local/bin:/usr/bin:/bin"
          "OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}" "LC_ALL=C")

# --- 3a. Without etc/bashrc: a clear stop ---------------------------------
status=0
"${cleanEnv[@]}" bash -c 'cd "$1" && ./Allrun' _ "$c" >"$run/out.noEnvironment" 2>&1 || status=$?
[ "$status" -ne 0 ] || { show "$run/out.noEnvironment"; fail "Allrun without etc/bashrc exited 0"; }
grep -q 'source .*etc/bashrc' "$run/out.noEnvironment" ||
    { show "$run/out.noEnvironment"; fail "Allrun without etc/bashrc did not say to source <tree>/etc/bashrc"; }
if compgen -G "$c/log.*" >/dev/null || [ -e "$c/0" ]; then
    fail "Allrun without etc/bashrc ran something: $(ls "$c")"
fi
echo "without etc/bashrc: Allrun exit status $status, message: $(head -n 1 "$run/out.noEnvironment")"

# --- 3b. With <prefix>/etc/bashrc: the whole chain -------------------------
start=$SECONDS
status=0
"${cleanEnv[@]}" bash -c '
    . "$1/etc/bashrc" || exit 1
    [ "$ISPH_PROJECT_DIR" = "$1" ] || { echo "ISPH_PROJECT_DIR=$ISPH_PROJECT_DIR, not $1"; exit 1; }
    [ "$(command -v isphFoam)" = "$1/bin/isphFoam" ] || { echo "isphFoam is $(command -v isphFoam)"; exit 1; }
    cd "$2" && ./Allrun' _ "$prefix" "$c" >"$run/out.Allrun" 2>&1 || status=$?
if [ "$status" -ne 0 ]; then
    show "$run/out.Allrun"
    fail "Allrun after . $prefix/etc/bashrc exited $status"
fi
[ -f "$c/log.isphFoam" ] || fail "no log.isphFoam"
grep -qx 'End' "$c/log.isphFoam" || { tail -n 20 "$c/log.isphFoam" 1>&2; fail "log.isphFoam has no line End"; }
for log in log.particleSetup log.sampleLeadingEdge log.dynamicPressure log.sampleSurface log.particlesToCsv; do
    [ -f "$c/$log" ] || fail "Allrun did not run ${log#log.}"
done
echo "with $prefix/etc/bashrc: Allrun exit status 0 in $((SECONDS - start)) s:"
sed 's/^/    /' "$run/out.Allrun"

# --- 3b'. Allrun again: what has run is skipped, the results are kept -----
cp "$c/log.isphFoam" "$run/log.isphFoam.first"
status=0
"${cleanEnv[@]}" bash -c '. "$1/etc/bashrc" && cd "$2" && ./Allrun' _ "$prefix" "$c" >"$run/out.again" 2>&1 || status=$?
[ "$status" -eq 0 ] || { show "$run/out.again"; fail "a second Allrun exited $status"; }
for app in particleSetup isphFoam; do
    grep -q "$app already run on case .*skipped" "$run/out.again" ||
        { show "$run/out.again"; fail "a second Allrun did not say that $app was skipped"; }
done
cmp -s "$c/log.isphFoam" "$run/log.isphFoam.first" || fail "a second Allrun changed log.isphFoam"
echo "Allrun again: exit status 0, every step skipped, log.isphFoam unchanged"

# --- 3c. Allclean: back to the copied case --------------------------------
"${cleanEnv[@]}" bash -c '. "$1/etc/bashrc" && cd "$2" && ./Allclean' _ "$prefix" "$c" >"$run/out.Allclean" 2>&1 ||
    { show "$run/out.Allclean"; fail "Allclean failed"; }
diff -r "$run/damBreak.asCopied" "$c" >"$run/out.diff" 2>&1 ||
    { show "$run/out.diff"; fail "Allclean left the case different from the copy"; }
echo "Allclean: the case is as copied"

# --- 3d. A failing step stops Allrun ---------------------------------------
b=$run/broken
cp -r "$run/damBreak.asCopied" "$b"
sed -i 's/^spacing[[:space:]].*/spacing             -1;/' "$b/system/particleSetupDict"
status=0
"${cleanEnv[@]}" bash -c '. "$1/etc/bashrc" && cd "$2" && ./Allrun' _ "$prefix" "$b" >"$run/out.broken" 2>&1 || status=$?
[ "$status" -ne 0 ] || { show "$run/out.broken"; fail "Allrun on a broken particleSetupDict exited 0"; }
grep -q "particleSetup failed" "$run/out.broken" && grep -q "$b" "$run/out.broken" &&
    grep -q "log.particleSetup" "$run/out.broken" ||
    { show "$run/out.broken"; fail "Allrun's failure message does not name the program, the case and the log"; }
[ ! -e "$b/log.isphFoam" ] || fail "Allrun went on to isphFoam after particleSetup failed"
echo "a failing particleSetup: Allrun exit status $status, stopped before isphFoam"

passed=1
echo "PASS"
