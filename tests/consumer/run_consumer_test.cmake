# Builds and installs cloudlayer, then builds the consumer project in project/ against the
# installed package with find_package(cloudlayer) and runs it on the EGL and OSMesa backends.
#
#   cmake -DSOURCE_DIR=<cloudlayer source root> -DWORK_DIR=<scratch dir>
#         [-DGENERATOR=<generator>] -P run_consumer_test.cmake
#
# WORK_DIR is removed first. Any failing step is a FATAL_ERROR carrying that step's output.
cmake_minimum_required(VERSION 3.25)

foreach(var SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "run_consumer_test: -D${var}=... is required")
  endif()
endforeach()
get_filename_component(SOURCE_DIR "${SOURCE_DIR}" ABSOLUTE)
get_filename_component(WORK_DIR "${WORK_DIR}" ABSOLUTE)
set(CONSUMER_SOURCE_DIR "${CMAKE_CURRENT_LIST_DIR}/project")
set(BUILD_DIR "${WORK_DIR}/build")
set(PREFIX "${WORK_DIR}/prefix")
set(CONSUMER_BUILD_DIR "${WORK_DIR}/consumer")

set(generator_args)
if(DEFINED GENERATOR AND NOT "${GENERATOR}" STREQUAL "")
  set(generator_args -G "${GENERATOR}")
endif()

cmake_host_system_information(RESULT jobs QUERY NUMBER_OF_LOGICAL_CORES)

# run_step(NAME <name> COMMAND <command...>): runs the command, fails with its output.
function(run_step)
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "NAME" "COMMAND")
  message(STATUS "consumer test: ${arg_NAME}")
  execute_process(COMMAND ${arg_COMMAND}
    RESULT_VARIABLE result
    OUTPUT_VARIABLE output
    ERROR_VARIABLE output)
  if(NOT result EQUAL 0)
    string(REPLACE ";" " " command_line "${arg_COMMAND}")
    message(FATAL_ERROR "consumer test: step '${arg_NAME}' failed (${result})\n"
      "command: ${command_line}\n${output}")
  endif()
  message(STATUS "${output}")
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

run_step(NAME "configure cloudlayer" COMMAND
  "${CMAKE_COMMAND}" ${generator_args} -S "${SOURCE_DIR}" -B "${BUILD_DIR}"
  -DCMAKE_BUILD_TYPE=Release
  -DCMAKE_INSTALL_PREFIX=${PREFIX}
  -DCLOUDLAYER_BUILD_TESTS=OFF
  -DCLOUDLAYER_BUILD_DEMO=OFF)
run_step(NAME "build cloudlayer" COMMAND
  "${CMAKE_COMMAND}" --build "${BUILD_DIR}" --parallel ${jobs})
run_step(NAME "install cloudlayer" COMMAND
  "${CMAKE_COMMAND}" --install "${BUILD_DIR}")

run_step(NAME "configure consumer" COMMAND
  "${CMAKE_COMMAND}" ${generator_args} -S "${CONSUMER_SOURCE_DIR}" -B "${CONSUMER_BUILD_DIR}"
  -DCMAKE_BUILD_TYPE=Release
  -DCMAKE_PREFIX_PATH=${PREFIX})
run_step(NAME "build consumer" COMMAND
  "${CMAKE_COMMAND}" --build "${CONSUMER_BUILD_DIR}" --parallel ${jobs})

# Single-config generators put the program at the top of the build tree; multi-config ones in
# a folder named after the configuration.
set(consumer "${CONSUMER_BUILD_DIR}/consumer")
if(NOT EXISTS "${consumer}" AND EXISTS "${CONSUMER_BUILD_DIR}/Release/consumer")
  set(consumer "${CONSUMER_BUILD_DIR}/Release/consumer")
endif()

foreach(backend egl osmesa)
  run_step(NAME "run consumer --backend ${backend}" COMMAND
    "${consumer}" --backend ${backend})
endforeach()

message(STATUS "consumer test: passed")
