# ctest script: fails if IMAGE defines or references heap allocation (malloc family, operator
# new/delete) or exception handling (throwing, the unwinder, personality routines).
cmake_minimum_required(VERSION 3.25)
execute_process(COMMAND ${NM} ${IMAGE} OUTPUT_VARIABLE symbols RESULT_VARIABLE failed)
if(failed OR symbols STREQUAL "")
  message(FATAL_ERROR "${NM} ${IMAGE} failed or listed nothing")
endif()
set(forbidden
    "^_?_?(malloc|free|calloc|realloc|memalign|aligned_alloc|posix_memalign)(_r)?$"
    "^_Zn[wa]"  # operator new, new[]
    "^_Zd[la]"  # operator delete, delete[]
    "^__cxa_(allocate_exception|throw|rethrow|begin_catch|end_catch|free_exception)$"
    "^_Unwind_"
    "^__gxx_personality_"
    "^__aeabi_unwind_cpp_pr")
string(REPLACE "\n" ";" lines "${symbols}")
set(found)
foreach(line IN LISTS lines)
  string(REGEX REPLACE "^.* " "" name "${line}")
  foreach(pattern IN LISTS forbidden)
    if(name MATCHES "${pattern}")
      list(APPEND found "${name}")
    endif()
  endforeach()
endforeach()
list(LENGTH lines count)
if(found)
  list(REMOVE_DUPLICATES found)
  string(REPLACE ";" "\n  " found "${found}")
  message(FATAL_ERROR "${IMAGE} holds heap or exception-handling symbols:\n  ${found}")
endif()
message(STATUS "${count} symbols in ${IMAGE}, none for the heap or exceptions")
