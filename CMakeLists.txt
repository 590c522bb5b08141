cmake_minimum_required(VERSION 3.25)
project(cloudlayer VERSION 0.4.0 LANGUAGES C CXX
  DESCRIPTION "Real-time cloud rendering after Harris & Lastra (2001) for VTK scenes")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(CLOUDLAYER_WERROR "Treat compiler warnings as errors (ON in CI)" OFF)
option(CLOUDLAYER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CLOUDLAYER_BUILD_TESTS "Build the tests" ON)
option(CLOUDLAYER_BUILD_DEMO "Build sim_demo" ON)

include(GNUInstallDirs)

find_package(glm REQUIRED)
include(cmake/cloudlayerGeographicLib.cmake)
include(cmake/cloudlayerErfa.cmake)
find_package(OpenGL REQUIRED COMPONENTS EGL)
find_package(X11 REQUIRED)
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonTransforms
  FiltersCore FiltersSources FiltersGeneral
  RenderingCore RenderingOpenGL2 IOImage ImagingCore InteractionStyle RenderingUI RenderingFreeType
  glew)
find_package(nlohmann_json 3 REQUIRED)
find_package(tomlplusplus 3 REQUIRED CONFIG) # configuration files (TOML), core library only

# Warnings for our own targets only (never for a consumer of the installed targets).
add_library(cloudlayer_warnings INTERFACE)
target_compile_options(cloudlayer_warnings INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wshadow -Wconversion -Wno-sign-conversion>
  $<$<BOOL:${CLOUDLAYER_WERROR}>:-Werror>)

if(CLOUDLAYER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(cloudlayer)
add_subdirectory(integration)
if(CLOUDLAYER_BUILD_DEMO)
  add_subdirectory(sim_demo)
endif()
if(CLOUDLAYER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# ---- install and package config: find_package(cloudlayer) -> cloudlayer::cloudlayer, cloudlayer::vtk
include(CMakePackageConfigHelpers)
install(EXPORT cloudlayerTargets NAMESPACE cloudlayer::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cloudlayer)
configure_package_config_file(cmake/cloudlayerConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/cloudlayerConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cloudlayer)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/cloudlayerConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES cmake/cloudlayerImportedLibrary.cmake cmake/cloudlayerGeographicLib.cmake
  cmake/cloudlayerErfa.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/cloudlayerConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/cloudlayerConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cloudlayer)
