# One interface target carries the project's warning set; every first-party target links it.
add_library(birp_warnings INTERFACE)
target_compile_options(birp_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow -Wdouble-promotion
  -Wold-style-cast -Wcast-align -Wnon-virtual-dtor -Woverloaded-virtual -Wnull-dereference
  -Wformat=2 -Wimplicit-fallthrough -Wmisleading-indentation -Wduplicated-cond
  -Wduplicated-branches -Wlogical-op -Wuseless-cast)
if(BIRP_WERROR)
  target_compile_options(birp_warnings INTERFACE -Werror)
endif()
