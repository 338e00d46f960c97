# Build step: prints text/data/bss of a Controller image, of the baseline image, and their
# difference: what libbirp and the runtime's Controller cost in that image's CONFIGURATION.
cmake_minimum_required(VERSION 3.25)
function(berkeley_sizes image out)
  execute_process(COMMAND ${SIZE} ${image} OUTPUT_VARIABLE table RESULT_VARIABLE failed)
  if(failed OR NOT table MATCHES "\n *([0-9]+)[ \t]+([0-9]+)[ \t]+([0-9]+)")
    message(FATAL_ERROR "${SIZE} ${image} failed:\n${table}")
  endif()
  set(${out} ${CMAKE_MATCH_1} ${CMAKE_MATCH_2} ${CMAKE_MATCH_3} PARENT_SCOPE)
endfunction()

berkeley_sizes(${IMAGE} image)
berkeley_sizes(${BASELINE} baseline)
set(difference)
foreach(i RANGE 2)
  list(GET image ${i} a)
  list(GET baseline ${i} b)
  math(EXPR d "${a} - ${b}")
  list(APPEND difference ${d})
endforeach()
list(JOIN image "  " image)
list(JOIN baseline "  " baseline)
list(JOIN difference "  " difference)
message("text/data/bss in bytes:\n"
        "  image (the Controller, ${CONFIGURATION}) ${image}\n"
        "  baseline image (startup, semihosting, console) ${baseline}\n"
        "  libbirp and the runtime in the ${CONFIGURATION} ${difference}")
