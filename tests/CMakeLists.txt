# Test tiers (CTest labels): unit (no GL), gl (headless context), slow.
find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory(unit)
add_subdirectory(gl)
include(consumer/tests.cmake)
include(cli/tests.cmake)
