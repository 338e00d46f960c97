# ctest script: configures tests/toolchain/probe with TOOLCHAIN_FILE and -DCMAKE_CXX_FLAGS=-O2
# (what once replaced a toolchain's CPU flags and produced an armv4t soft-float build), builds
# its object and requires every regular expression in EXPECT to match `readelf -h -A` of it.
cmake_minimum_required(VERSION 3.25)
foreach(var TOOLCHAIN_FILE PROBE_DIR SCRATCH_DIR READELF EXPECT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_cpu_flags.cmake needs -D${var}=...")
  endif()
endforeach()

file(REMOVE_RECURSE ${SCRATCH_DIR})
execute_process(
  COMMAND ${CMAKE_COMMAND} -S ${PROBE_DIR} -B ${SCRATCH_DIR} -DCMAKE_TOOLCHAIN_FILE=${TOOLCHAIN_FILE}
          -DCMAKE_CXX_FLAGS=-O2 -DCMAKE_BUILD_TYPE=
  RESULT_VARIABLE configured OUTPUT_VARIABLE log ERROR_VARIABLE log)
if(NOT configured EQUAL 0)
  message(FATAL_ERROR "configuring the probe failed:\n${log}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${SCRATCH_DIR}
                RESULT_VARIABLE built OUTPUT_VARIABLE log ERROR_VARIABLE log)
if(NOT built EQUAL 0)
  message(FATAL_ERROR "building the probe failed:\n${log}")
endif()

file(GLOB_RECURSE objects ${SCRATCH_DIR}/*/probe.cpp.o ${SCRATCH_DIR}/*/probe.cpp.obj)
list(LENGTH objects count)
if(NOT count EQUAL 1)
  message(FATAL_ERROR "expected one probe object, found: ${objects}")
endif()
execute_process(COMMAND ${READELF} -h -A ${objects} OUTPUT_VARIABLE attributes
                RESULT_VARIABLE read)
if(NOT read EQUAL 0)
  message(FATAL_ERROR "${READELF} failed on ${objects}")
endif()

set(missing)
foreach(pattern IN LISTS EXPECT)
  if(NOT attributes MATCHES "${pattern}")
    list(APPEND missing "${pattern}")
  endif()
endforeach()
if(missing)
  string(REPLACE ";" "\n  " missing "${missing}")
  message(FATAL_ERROR "the probe built with -DCMAKE_CXX_FLAGS=-O2 lacks:\n  ${missing}\n"
                      "readelf -h -A says:\n${attributes}")
endif()
message(STATUS "CPU flags survive -DCMAKE_CXX_FLAGS=-O2:\n${attributes}")
