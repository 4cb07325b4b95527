# The install as a user sees it: installedTutorial.sh installs this build into
# a scratch prefix, runs a coarse short copy of the installed damBreak
# tutorial with . <prefix>/etc/bashrc in a clean environment, and checks that
# without it Allrun stops with a clear message (see the script's header).
add_test(NAME Install.DamBreakRunsFromAnInstalledPrefix
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/installedTutorial.sh"
                 "${CMAKE_COMMAND}" "${PROJECT_BINARY_DIR}" "${PROJECT_SOURCE_DIR}")
set_tests_properties(Install.DamBreakRunsFromAnInstalledPrefix PROPERTIES
                     LABELS solver ENVIRONMENT OMP_NUM_THREADS=1 TIMEOUT 300)
