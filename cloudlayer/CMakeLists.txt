# cloudlayer: the core library. Pure C++ on GLM, GeographicLib and ERFA: no VTK, no OpenGL.
configure_file(include/cloudlayer/Version.h.in
  ${CMAKE_CURRENT_BINARY_DIR}/include/cloudlayer/Version.h @ONLY)

# Every src/*.cpp is part of the library (one class or concept per file, named after it).
file(GLOB CLOUDLAYER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(cloudlayer STATIC ${CLOUDLAYER_SOURCES})
add_library(cloudlayer::cloudlayer ALIAS cloudlayer)
set_target_properties(cloudlayer PROPERTIES EXPORT_NAME cloudlayer)
target_include_directories(cloudlayer PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
find_package(Threads REQUIRED) # parallelFor
target_link_libraries(cloudlayer
  PUBLIC glm::glm Threads::Threads
  PRIVATE cloudlayer::GeographicLib cloudlayer::Erfa tomlplusplus::tomlplusplus
    $<BUILD_INTERFACE:cloudlayer_warnings>)
target_compile_features(cloudlayer PUBLIC cxx_std_20)

install(TARGETS cloudlayer EXPORT cloudlayerTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/cloudlayer DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.h")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/cloudlayer/Version.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/cloudlayer)
