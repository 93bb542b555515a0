# The command line: version, help of every subcommand, and the printed figures users rely on.
function(cli_test name regex)
  add_test(NAME cli.${name} COMMAND twinflume ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES LABELS "unit;quick" PASS_REGULAR_EXPRESSION "${regex}")
endfunction()

cli_test(version "twinflume [0-9]+\\.[0-9]+\\.[0-9]+" --version)
foreach(sub check paddle theory run sweep report)
  cli_test(help_${sub} "Usage: .*${sub}" ${sub} --help)
endforeach()
# Linear theory of U15 (cases.md: k = 0.7200 1/m, Biesel H/S = 0.7161).
cli_test(check_U15_wave_number "k = 0\\.7200 1/m" check ${PROJECT_SOURCE_DIR}/benchmarks/regular/U15.toml)
cli_test(check_U15_biesel "H/S = 0\\.716" check ${PROJECT_SOURCE_DIR}/benchmarks/regular/U15.toml)

# The size of a run at the scene's dx: solitary B's water area (Table 1: 755 m2, 75,510 SPH
# particles at 0.1 m) over dx^2.
cli_test(check_solitary_B_size "size at dx = 0\\.1 m: about 75[56][0-9][0-9] fluid points \\(initial water area 75[56]\\.[0-9] m2"
         check ${PROJECT_SOURCE_DIR}/benchmarks/solitary_B/solitary_B.toml)

# A dx whose run cannot fit in memory is refused before anything is allocated (exit code 2).
cli_test(run_dx_beyond_memory "key '--dx': expected a dx whose sph run fits this machine's"
         run ${PROJECT_SOURCE_DIR}/benchmarks/solitary_A/solitary_A.toml --solver sph --dx 1e-5
         --out ${CMAKE_CURRENT_BINARY_DIR}/never_run)

add_test(NAME cli.unknown_subcommand COMMAND twinflume fly)
set_tests_properties(cli.unknown_subcommand PROPERTIES LABELS "unit;quick" WILL_FAIL TRUE)

# theory writes the gauges.csv layout: the header names time_s and the scene's gauges.
add_test(NAME cli.theory_U15
         COMMAND ${CMAKE_COMMAND} -DTWINFLUME=$<TARGET_FILE:twinflume>
                 -DSCENE=${PROJECT_SOURCE_DIR}/benchmarks/regular/U15.toml
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/U15_theory.csv
                 -DHEADER=time_s,WGA,WGB,WGC,WGD,WGE,WGF -P ${CMAKE_CURRENT_SOURCE_DIR}/theory_header.cmake)
set_tests_properties(cli.theory_U15 PROPERTIES LABELS "unit;quick")

