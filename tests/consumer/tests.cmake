# Included from tests/CMakeLists.txt: installs cloudlayer into a scratch prefix and builds and
# runs tests/consumer/project against it through find_package(cloudlayer).
add_test(NAME consumer_find_package
  COMMAND "${CMAKE_COMMAND}"
    "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}"
    "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_work"
    "-DGENERATOR=${CMAKE_GENERATOR}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake")
set_tests_properties(consumer_find_package PROPERTIES LABELS "gl;slow" TIMEOUT 900)
