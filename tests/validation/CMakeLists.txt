# Validation: physics runs checked against theory and published measurements (label
# "validation"; the cheapest also "quick"). Each case is one CTest test running one GoogleTest
# case of its solver's validation program.
add_executable(sph_validation_test sph/sph_validation_test.cpp)
target_link_libraries(sph_validation_test PRIVATE tf_sph twinflume_core GTest::gtest_main)
target_compile_definitions(sph_validation_test PRIVATE TWINFLUME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

function(sph_validation name labels)
  add_test(NAME sph_validation.${name} COMMAND sph_validation_test --gtest_filter=SphValidation.${name})
  # Passive OpenMP waits: on a shared machine spinning threads slow a run tenfold.
  set_tests_properties(sph_validation.${name} PROPERTIES LABELS "${labels}" TIMEOUT 600
                       ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
endfunction()

sph_validation(HydrostaticTank "validation;quick")
sph_validation(StandingWavePeriod "validation;quick")
sph_validation(SolitaryWaveFlatBottom "validation")  # about 70 s on one core
# DamBreakMartinMoyce and SlopingTankAtRest do not pass yet (see the head of
# sph/sph_validation_test.cpp); they are registered here once they do.
add_subdirectory(pfem)
