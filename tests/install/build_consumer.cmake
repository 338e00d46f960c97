# cmake -DSOURCE=DIR -DBINARY=DIR -DPREFIX=DIR [-DTOOLCHAIN=FILE] [-DFLAGS=...] [-DOPTIONS=-DA=1;...]
#       [-DTARGET=NAME -DEMULATOR="..." -DEXPECT=REGEX] -P build_consumer.cmake
# Configures and builds a project out of tree against the birp installed in PREFIX (as a user
# would: find_package through CMAKE_PREFIX_PATH), then runs its program TARGET if given, which
# must exit 0 and print what EXPECT matches.
file(REMOVE_RECURSE ${BINARY})
set(configure ${CMAKE_COMMAND} -S ${SOURCE} -B ${BINARY} -DCMAKE_PREFIX_PATH=${PREFIX}
              -DCMAKE_BUILD_TYPE=Release)
if(TOOLCHAIN)
  list(APPEND configure -DCMAKE_TOOLCHAIN_FILE=${TOOLCHAIN})
endif()
list(APPEND configure ${OPTIONS})
if(FLAGS)
  list(APPEND configure "-DCMAKE_CXX_FLAGS=${FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${FLAGS}")
endif()
set(steps configure build)
# Every core: in the bare-metal stages the images' build is the only test running (the others
# wait on it as a fixture), and built one file at a time it was half of each stage.
cmake_host_system_information(RESULT cores QUERY NUMBER_OF_LOGICAL_CORES)
set(build ${CMAKE_COMMAND} --build ${BINARY} --parallel ${cores})
if(TARGET)
  separate_arguments(run UNIX_COMMAND "${EMULATOR}")
  list(APPEND run ${BINARY}/${TARGET})
  list(APPEND steps run)
endif()
foreach(step IN LISTS steps)
  execute_process(COMMAND ${${step}} RESULT_VARIABLE status OUTPUT_VARIABLE said
                  ERROR_VARIABLE said)
  message("${said}")
  list(JOIN ${step} " " command)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "the consumer's ${step} step failed (${status}): ${command}")
  endif()
  if(step STREQUAL "run" AND NOT said MATCHES "${EXPECT}")
    message(FATAL_ERROR "${command} did not print what it should (${EXPECT})")
  endif()
endforeach()
