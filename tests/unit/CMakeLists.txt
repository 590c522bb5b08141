# Unit tests of the core library cloudlayer::cloudlayer (CTest label `unit`): no GL, no VTK.
# Every *Test.cpp here is part of the unit test executable.
file(GLOB UNIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Test.cpp)
add_executable(cloudlayer_unit_tests ${UNIT_TEST_SOURCES})
target_link_libraries(cloudlayer_unit_tests PRIVATE
  cloudlayer::cloudlayer
  GTest::gtest_main
  cloudlayer_warnings)

gtest_discover_tests(cloudlayer_unit_tests PROPERTIES LABELS unit)
