# libFuzzer targets for cloudlayer's parsers of untrusted text: METAR reports and configuration
# (TOML) files through the validation layer. A separate small build, because libFuzzer needs
# clang and the main build uses gcc: scripts/run-fuzz.sh configures it with clang++-14 and runs
# each target for a bounded time on a seed corpus (shipped files, test data).
#
#   cmake -S fuzz -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 -DCLOUDLAYER_FUZZ=ON
cmake_minimum_required(VERSION 3.25)
project(cloudlayer_fuzz LANGUAGES CXX)

option(CLOUDLAYER_FUZZ "Build the libFuzzer targets (needs clang with libFuzzer)" ON)
if(NOT CLOUDLAYER_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "The fuzz targets need clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/..)
find_package(glm REQUIRED)
include(${ROOT}/cmake/cloudlayerGeographicLib.cmake)
include(${ROOT}/cmake/cloudlayerErfa.cmake) # UtcTime (leap seconds)
# toml++ header-only here, so that its parser is instrumented too and the fuzzer can find its
# way into valid TOML (the main build links Debian's shared library).
find_path(TOMLPLUSPLUS_INCLUDE_DIR toml++/toml.h REQUIRED)

set(SANITIZE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
# The parsers and what they call: no VTK, no GL, nothing else of the library.
add_library(cloudlayer_parsers STATIC
  ${ROOT}/cloudlayer/src/CloudType.cpp
  ${ROOT}/cloudlayer/src/ConfigReader.cpp
  ${ROOT}/cloudlayer/src/Errors.cpp
  ${ROOT}/cloudlayer/src/Metar.cpp
  ${ROOT}/cloudlayer/src/SceneFile.cpp
  ${ROOT}/cloudlayer/src/Suggest.cpp
  ${ROOT}/cloudlayer/src/UtcTime.cpp
  ${ROOT}/cloudlayer/src/Weather.cpp
  ${ROOT}/cloudlayer/src/WeatherFile.cpp)
target_include_directories(cloudlayer_parsers PUBLIC ${ROOT}/cloudlayer/include)
target_include_directories(cloudlayer_parsers SYSTEM PRIVATE ${TOMLPLUSPLUS_INCLUDE_DIR})
target_compile_definitions(cloudlayer_parsers PRIVATE TOML_HEADER_ONLY=1)
target_link_libraries(cloudlayer_parsers PUBLIC glm::glm PRIVATE cloudlayer::GeographicLib cloudlayer::Erfa)
# fuzzer-no-link: instrument the library; the targets link libFuzzer's main.
target_compile_options(cloudlayer_parsers PRIVATE -fsanitize=fuzzer-no-link,address,undefined
  -fno-sanitize-recover=all -fno-omit-frame-pointer)

foreach(target fuzz_metar fuzz_weather_file)
  add_executable(${target} ${CMAKE_CURRENT_SOURCE_DIR}/${target}.cpp)
  target_link_libraries(${target} PRIVATE cloudlayer_parsers)
  target_compile_options(${target} PRIVATE ${SANITIZE})
  target_link_options(${target} PRIVATE ${SANITIZE})
endforeach()
