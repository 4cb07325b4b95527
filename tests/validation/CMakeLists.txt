# Dam-break validation (issue #4): tutorials/damBreak run from a copy in the
# build folder, then checked.  Each check is its own test, so that a report
# shows which finding holds; they share the run through a ctest fixture.
#
#   label "validation" (ctest -L validation): the tutorial as it is, dx = 0.02 m,
#     5000 fluid particles, to t = 1.207 s (about a minute on one thread).
#   label "fast" (in the default suite): dx = 0.05 m, 800 fluid particles, to
#     Martin & Moyce's T = 3.07 (a few seconds), with looser bounds.
set(ISPH_DAMBREAK_SCRIPT "${CMAKE_CURRENT_SOURCE_DIR}/damBreak.sh")

function(isph_dam_break_tests variant label)
  set(work "${CMAKE_CURRENT_BINARY_DIR}/damBreak-${variant}")
  set(case_dir "${work}/tutorials/damBreak")
  set(fixture "damBreak_${variant}_run")
  add_test(NAME damBreak.${variant}.run
           COMMAND "${ISPH_DAMBREAK_SCRIPT}" run "${PROJECT_SOURCE_DIR}" "${ISPH_BIN_DIR}"
                   "${work}" ${variant})
  set_tests_properties(damBreak.${variant}.run PROPERTIES
    FIXTURES_SETUP ${fixture} LABELS ${label} ENVIRONMENT OMP_NUM_THREADS=1 TIMEOUT 1800)
  # The checks: name, then arguments after the case folder.
  set(checks ${ARGN})
  list(LENGTH checks n)
  math(EXPR last "${n} - 1")
  foreach(i RANGE 0 ${last})
    list(GET checks ${i} check)
    string(REPLACE ":" ";" parts "${check}")
    list(GET parts 0 name)
    list(REMOVE_AT parts 0)
    add_test(NAME damBreak.${variant}.${name}
             COMMAND "${ISPH_DAMBREAK_SCRIPT}" ${name} "${case_dir}" ${parts})
    set_tests_properties(damBreak.${variant}.${name} PROPERTIES
      FIXTURES_REQUIRED ${fixture} LABELS ${label}
      ENVIRONMENT "OMP_NUM_THREADS=1;BIN_DIR=${ISPH_BIN_DIR}")
  endforeach()
endfunction()

# Bounds and where they come from:
#  front: Martin & Moyce (1952), Fig. 3, n^2 = 2, the points with T = n t
#    sqrt(g/a) <= 3 (9 points, both series).  Unshifted the simulation leads
#    the experiment (an instantaneous release against a gate: an independent
#    incompressible VOF solution of the same release is ahead by as much, and
#    Koshizuka & Oka's MPS by 0.25-0.31 in T), so that comparison is reported
#    without a bound; with the measurement delayed by its best fit the delay
#    must lie in [0.1, 0.35] in T and the mean error after it be <= 0.06.
#  peakPressure: Shao & Gotoh, at T = t sqrt(g/a) = 0.35 the largest pressure
#    is about half the initial hydrostatic maximum rho g 2a: "about half"
#    taken as 0.5 +- 20%, [0.4, 0.6].
#  hydrostatic: Shao & Gotoh, by T = 1.05 the pressure near the dam site is
#    close to hydrostatic: RMS of p_dynamic/(rho g a) over the fluid with
#    x <= a below 0.2 (a tenth of the initial hydrostatic maximum 2 rho g a)
#    and below its value at T = 0.35.
#  bedProbe: a smooth bed pressure at the back wall (the paper's pressure
#    histories), sampled every step: the 99th percentile of the step-to-step
#    jump at most 0.05 rho g a.
isph_dam_break_tests(full validation
  front:0.1:0.35:0.06
  peakPressure:0.4:0.6
  hydrostatic:0.2
  bedProbe:0.05
  fieldsKept)

# Fast variant, dx = 0.05 a (2.5 times coarser): the best-fit delay of the
# front in [0.05, 0.45] with a mean error after it at most 0.10; the peak
# pressure at T = 0.35 about half of rho g 2a within +-40%, [0.3, 0.7]; the
# post-processing leaves the solver's arrays alone.
isph_dam_break_tests(fast fast
  front:0.05:0.45:0.10
  peakPressure:0.3:0.7
  fieldsKept)

# Solitary-wave run-up validation (issue #5): tutorials/solitaryWaveRunup
# against Synolakis' laboratory profiles, H/d = 0.28, 1:19.85 beach.
#   label "validation": the tutorial, dx = d/20 (9311 fluid particles), to
#     t sqrt(g/d) = 65 (8-15 minutes on one thread); a finished run with
#     the same dictionaries in the build folder is only post-processed again.
#   label "solver" (in the default suite): dx = d/8 (1485 fluid particles), to
#     t sqrt(g/d) = 20 (about 10 s on one thread), looser bounds.
set(ISPH_SOLITARY_SCRIPT "${CMAKE_CURRENT_SOURCE_DIR}/solitaryWaveRunup.sh")

function(isph_solitary_wave_tests variant label)
  set(work "${CMAKE_CURRENT_BINARY_DIR}/solitaryWaveRunup-${variant}")
  set(case_dir "${work}/tutorials/solitaryWaveRunup")
  set(fixture "solitaryWaveRunup_${variant}_run")
  add_test(NAME solitaryWaveRunup.${variant}.run
           COMMAND "${ISPH_SOLITARY_SCRIPT}" run "${PROJECT_SOURCE_DIR}" "${ISPH_BIN_DIR}"
                   "${work}" ${variant})
  set_tests_properties(solitaryWaveRunup.${variant}.run PROPERTIES
    FIXTURES_SETUP ${fixture} LABELS ${label} ENVIRONMENT OMP_NUM_THREADS=1 TIMEOUT 3600)
  set(checks ${ARGN})
  list(LENGTH checks n)
  math(EXPR last "${n} - 1")
  foreach(i RANGE 0 ${last})
    list(GET checks ${i} check)
    string(REPLACE ":" ";" parts "${check}")
    list(GET parts 0 name)
    string(REPLACE ";" "_" testName "${parts}")
    list(REMOVE_AT parts 0)
    add_test(NAME solitaryWaveRunup.${variant}.${testName}
             COMMAND "${ISPH_SOLITARY_SCRIPT}" ${name} "${case_dir}" ${parts})
    set_tests_properties(solitaryWaveRunup.${variant}.${testName} PROPERTIES
      FIXTURES_REQUIRED ${fixture} LABELS ${label})
  endforeach()
endfunction()

# Bounds and where they come from:
#  crest T:height:position: the largest simulated eta/d against the largest
#    measured one at t sqrt(g/d) = T, no time shift: height within 0.04 d
#    (issue #5), position within 1 d (5% of the 21 d the crest travels from
#    x0 to its t sqrt(g/d) = 20 place; the laboratory's points near the
#    crest are 0.25-0.6 d apart).
#  rms T:bound: RMS of eta/d - eta_lab/d over the laboratory points inside
#    the wet simulated range, below 0.04 (the crest bound) at every
#    laboratory time from 10 to 30 (issue #5's 10-30; measured 0.017-0.035
#    with the tutorial's lattice and viscosity table).
#  report: RMS and max at every laboratory time (printed, no bound).
#  runup ref:tol: the maximum R/d within 0.1 of the laboratory's 0.46 (the
#    highest wet point of Synolakis' profiles, x/d = 8.43 at T = 40; the
#    profiles end there, so the true maximum may be higher).
#  frontPressureSteps T:lo:hi:share: Shao & Gotoh, at t sqrt(g/d) = 20 the
#    pressure in the still water just in front of the breaking front reaches
#    about twice the hydrostatic value: sum p / sum p_hydrostatic over the bed
#    layer (within 2 dx of the bed) in the 1 d in front of the front face (the
#    profile's steepest descent), "about twice" as 2 +- 25%, [1.5, 2.5], on at
#    least 90% of the time steps within t sqrt(g/d) = 20 -+ 0.1 (issue #15's
#    single-state form of the finding), which the window tests write by
#    continuing the run from t sqrt(g/d) = 19.
#  dynamicDecaySteps fraction: Shao & Gotoh, at 30-45 the dynamic pressure
#    has mostly vanished: the median |p_dynamic| over each panel of Fig. 3,
#    its median over the time steps of its window, at 30 and at 45 at most
#    half its value at 20.
#  mass: no particle lost (through the beach or out of the domain), the
#    fluid count at every snapshot that of t = 0 (the mass is uniform).
isph_solitary_wave_tests(full validation
  crest:15:0.04:1.0
  crest:20:0.04:1.0
  rms:10:0.04
  rms:15:0.04
  rms:20:0.04
  rms:25:0.04
  rms:30:0.04
  report
  runup:0.46:0.1
  mass)

# The windows around the three instants of Fig. 3 (every step; about 15 s
# each), then the two pressure findings on their steps.
set(solitary_case "${CMAKE_CURRENT_BINARY_DIR}/solitaryWaveRunup-full/tutorials/solitaryWaveRunup")
foreach(T 20 30 45)
  add_test(NAME solitaryWaveRunup.full.window_${T}
           COMMAND "${ISPH_SOLITARY_SCRIPT}" window "${solitary_case}" ${T})
  set_tests_properties(solitaryWaveRunup.full.window_${T} PROPERTIES
    FIXTURES_REQUIRED solitaryWaveRunup_full_run FIXTURES_SETUP solitaryWaveRunup_full_windows
    LABELS validation ENVIRONMENT "OMP_NUM_THREADS=1;BIN_DIR=${ISPH_BIN_DIR}" TIMEOUT 600)
endforeach()
add_test(NAME solitaryWaveRunup.full.frontPressureSteps_20_1.5_2.5_0.9
         COMMAND "${ISPH_SOLITARY_SCRIPT}" frontPressureSteps "${solitary_case}" 20 1.5 2.5 0.9)
add_test(NAME solitaryWaveRunup.full.dynamicDecaySteps_0.5
         COMMAND "${ISPH_SOLITARY_SCRIPT}" dynamicDecaySteps "${solitary_case}" 0.5)
set_tests_properties(solitaryWaveRunup.full.frontPressureSteps_20_1.5_2.5_0.9
                     solitaryWaveRunup.full.dynamicDecaySteps_0.5 PROPERTIES
  FIXTURES_REQUIRED "solitaryWaveRunup_full_run;solitaryWaveRunup_full_windows" LABELS validation)

# Coarse variant, dx = d/8: the wave is 2.2 spacings high and loses a third
# of its height over 20 d of travel at that resolution (crest 0.22-0.24 d at
# t sqrt(g/d) = 15 and 20), so only its timing is held close: crest position
# within 2 d, height within 0.2 d (five times the full bound), RMS below 0.15.
isph_solitary_wave_tests(fast solver
  crest:15:0.2:2.0
  crest:20:0.2:2.0
  rms:15:0.15
  rms:20:0.15
  report
  mass)

# The impact-pressure validation: tutorials/damBreakImpact, the 2D section
# of Lobovsky et al. (2014), H = 0.3 m, H/dx = 40 (3200 fluid particles), to
# t sqrt(g/H) = 7 (about a minute on one thread), its wall probes sampled
# every step against the experiment's sensors P1, P3, P4.  The bound, issue
# #23's for the tutorial's resolution: the plateau mean |p - p_exp| over
# 3 <= t sqrt(g/H) <= 5.5 at most 0.10 rho g H at P1, P3 and P4; the arrival,
# the noise and the second rise are reported (their bounds belong to the
# H/dx = 160 run: tutorials/damBreakImpact/validation/wallPressure.py
# --bounds refined, whose header says how each is measured).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  set(work "${CMAKE_CURRENT_BINARY_DIR}/damBreakImpact")
  add_test(NAME damBreakImpact.run
           COMMAND "${ISPH_DAMBREAK_SCRIPT}" runTutorial "${PROJECT_SOURCE_DIR}" "${ISPH_BIN_DIR}"
                   "${work}" damBreakImpact)
  set_tests_properties(damBreakImpact.run PROPERTIES
    FIXTURES_SETUP damBreakImpact_run LABELS validation ENVIRONMENT OMP_NUM_THREADS=1
    TIMEOUT 3600)
  add_test(NAME damBreakImpact.plateau
           COMMAND "${Python3_EXECUTABLE}"
                   "${work}/tutorials/damBreakImpact/validation/wallPressure.py"
                   "${work}/tutorials/damBreakImpact" --check plateau --bounds tutorial)
  set_tests_properties(damBreakImpact.plateau PROPERTIES
    FIXTURES_REQUIRED damBreakImpact_run LABELS validation)
endif()

# The 2D/3D check (issue #22): the dam break of tutorials/damBreak in 2D and
# as a 3D slab 8 dx wide between free-slip side walls, both with free-slip
# walls, to T = 3.1 (tests/validation/damBreakSlab.sh; some 15 minutes on
# one thread, most of it the 3D run's 288 000 particles).  Bounds, the
# issue's: the front's mean |Z_3D - Z_2D| at most 0.03 over
# 0.5 <= T <= 2.8, the back-wall bed probe's mean difference at most
# 0.05 rho g a.
set(ISPH_SLAB_SCRIPT "${CMAKE_CURRENT_SOURCE_DIR}/damBreakSlab.sh")
set(ISPH_SLAB_WORK "${CMAKE_CURRENT_BINARY_DIR}/damBreakSlab")
add_test(NAME damBreakSlab.run
         COMMAND "${ISPH_SLAB_SCRIPT}" run "${PROJECT_SOURCE_DIR}" "${ISPH_BIN_DIR}" "${ISPH_SLAB_WORK}")
set_tests_properties(damBreakSlab.run PROPERTIES FIXTURES_SETUP damBreakSlab_run
  LABELS validation ENVIRONMENT OMP_NUM_THREADS=1 TIMEOUT 3600)
foreach(check front:0.03 bedProbe:0.05)
  string(REPLACE ":" ";" parts "${check}")
  list(GET parts 0 name)
  list(GET parts 1 bound)
  add_test(NAME damBreakSlab.${name} COMMAND "${ISPH_SLAB_SCRIPT}" ${name} "${ISPH_SLAB_WORK}" ${bound})
  set_tests_properties(damBreakSlab.${name} PROPERTIES FIXTURES_REQUIRED damBreakSlab_run
    LABELS validation)
endforeach()

# Lobovsky et al.'s tank at its real width (issue #22): tutorials/damBreakImpact3D,
# H/dx = 20 (8000 fluid particles, 75 000 in all), to t sqrt(g/H) = 7 (some
# 5 minutes on one thread), the sensors on the downstream wall's centreline.
# The bound, the issue's: plateau mean |p - p_exp| over 3 <= t sqrt(g/H) <= 5.5
# at most 0.10 rho g H at P3 and P4; the arrival, the second rise and the
# noise are reported (tutorials/damBreakImpact3D/validation/wallPressure.py).
if(Python3_FOUND)
  set(work "${CMAKE_CURRENT_BINARY_DIR}/damBreakImpact3D")
  add_test(NAME damBreakImpact3D.run
           COMMAND "${ISPH_DAMBREAK_SCRIPT}" runTutorial "${PROJECT_SOURCE_DIR}" "${ISPH_BIN_DIR}"
                   "${work}" damBreakImpact3D)
  set_tests_properties(damBreakImpact3D.run PROPERTIES
    FIXTURES_SETUP damBreakImpact3D_run LABELS validation ENVIRONMENT OMP_NUM_THREADS=1
    TIMEOUT 3600)
  add_test(NAME damBreakImpact3D.plateau
           COMMAND "${Python3_EXECUTABLE}"
                   "${work}/tutorials/damBreakImpact3D/validation/wallPressure.py"
                   "${work}/tutorials/damBreakImpact3D" --check plateau)
  set_tests_properties(damBreakImpact3D.plateau PROPERTIES
    FIXTURES_REQUIRED damBreakImpact3D_run LABELS validation)
endif()
