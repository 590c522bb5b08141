# Unit tests of the core library cloudlayer::cloudlayer (CTest label `unit`): no GL, no VTK.
add_executable(cloudlayer_unit_tests
  BackendTest.cpp
  ErrorsTest.cpp
  FlightSegmentsTest.cpp
  FrameStatisticsTest.cpp
  ImageMetricsTest.cpp
  SuggestTest.cpp
  VersionTest.cpp
)
target_link_libraries(cloudlayer_unit_tests PRIVATE
  cloudlayer::cloudlayer
  GTest::gtest_main
  cloudlayer_warnings)

gtest_discover_tests(cloudlayer_unit_tests PROPERTIES LABELS unit)
