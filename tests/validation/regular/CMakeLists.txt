# Regular waves (issue 5): a short, coarse U15 through `twinflume run`, first gauges' height
# within 10 % of the Biesel height. Label validation (a few minutes).
add_executable(regular_validation_test regular_validation_test.cpp)
target_link_libraries(regular_validation_test PRIVATE tf_runner GTest::gtest_main)
target_compile_definitions(regular_validation_test PRIVATE TWINFLUME_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           TWINFLUME_EXE="$<TARGET_FILE:twinflume>")
add_dependencies(regular_validation_test twinflume)
# SPH meets it (dx = 0.05 m, alpha = 0.005 as the benchmark: H at WGA +0.2 %, at WGB -4.3 %,
# 4.5 minutes on two cores, 2026-12-15; alpha = 0.01: -2.8 %, -8.3 %); with alpha = 0.02 it did
# not (-8.4 %, -15.5 %). PFEM met it once its
# free surface kept the continuity rows (commit 1ad62f0: WGA -4.7 %, WGB -8.0 %) and misses by a
# hair since the contact-edge term (commit 3c29073: -2.2 %, -10.3 %); since the FIC term takes
# the inertia (commit 3566304) it passes, with WGA -1.1 % and WGB -1.8 % then and -2.7 % and
# -1.9 % with the outline-keeping remeshing (commit 87e98f7, phase 0.002 and 0.007 T), and
# -0.5 % and -0.9 % at commit cd6582d (phase 0.002 and 0.007 T), whose steps made its 19,000
# nodes take 4 min 44 s on two threads alone (10 minutes before): it joins the suite.
foreach(solver Sph Pfem)
  add_test(NAME regular_validation.U15Short${solver} COMMAND regular_validation_test
           --gtest_filter=RegularValidation.U15Short${solver})
  set_tests_properties(regular_validation.U15Short${solver} PROPERTIES LABELS "validation" TIMEOUT 1800
                       ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
endforeach()
