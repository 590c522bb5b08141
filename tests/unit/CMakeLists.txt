# Unit tests of the core library cloudlayer::cloudlayer (CTest label `unit`): no GL, no VTK.
# Every *Test.cpp here is part of the unit test executable.
file(GLOB UNIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Test.cpp)
add_executable(cloudlayer_unit_tests ${UNIT_TEST_SOURCES})
target_link_libraries(cloudlayer_unit_tests PRIVATE
  cloudlayer::cloudlayer
  GTest::gtest_main
  cloudlayer_warnings)

gtest_discover_tests(cloudlayer_unit_tests PROPERTIES LABELS unit)

# Checks that take seconds (Monte Carlo convergence, ...): gtest names DISABLED_Slow*, skipped by
# the unit tier, run here under the label `slow`.
add_test(NAME cloudlayer_unit_slow
  COMMAND cloudlayer_unit_tests --gtest_also_run_disabled_tests --gtest_filter=*.DISABLED_Slow*)
set_tests_properties(cloudlayer_unit_slow PROPERTIES LABELS slow)
