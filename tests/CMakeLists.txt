# Every test is a CTest test with labels: unit (GoogleTest, fast), validation (physics runs),
# quick (the subset that runs in under 5 minutes: `ctest -L quick`).

# tests/unit/<module>/*_test.cpp: one GoogleTest executable each, linked to tf_<module>,
# labelled unit and quick.
function(twinflume_unit_tests module)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/${module}/*_test.cpp)
  foreach(src ${sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE tf_${module} ${ARGN} GTest::gtest_main GTest::gmock)
    target_compile_definitions(${name} PRIVATE TWINFLUME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    # One CTest test per executable (it runs all its cases); gtest_discover_tests cannot carry
    # two labels through its discovery script.
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES LABELS "unit;quick")
  endforeach()
endfunction()

twinflume_unit_tests(scene tf_reference)  # benchmark_scenes_test checks the NTHMP geometry
twinflume_unit_tests(reference)
twinflume_unit_tests(waves)
twinflume_unit_tests(output hdf5::hdf5)  # snapshot_writer_test reads the file back
# provenance_test runs cmake/BuildCommit.cmake on a scratch repository.
target_compile_definitions(provenance_test PRIVATE TWINFLUME_CMAKE_COMMAND="${CMAKE_COMMAND}")
twinflume_unit_tests(sph twinflume_core hdf5::hdf5)  # sph_restart_test reads snapshots back
# inline_openmp_regions_test opens regions; pfem_restart_test reads snapshots back
twinflume_unit_tests(pfem twinflume_core OpenMP::OpenMP_CXX hdf5::hdf5)
twinflume_unit_tests(metrics)
twinflume_unit_tests(runner)

add_subdirectory(scenes)
add_subdirectory(report)
add_subdirectory(sweep)
add_subdirectory(validation)
add_subdirectory(validation/regular)  # issue 5: a short U15 through `twinflume run`
add_subdirectory(cli)
