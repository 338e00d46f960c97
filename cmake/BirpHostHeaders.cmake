# CLI11, toml++ and nlohmann-json are header-only libraries of the build machine (Debian's libcli11-dev and
# libtomlplusplus-dev). A cross build must not search the build machine's /usr/include (its C
# library would shadow the target's), so each is reached through a directory that links to its
# own folder only. toml++ is used header-only (Debian's CMake package would link its x86 .so).
function(birp_host_header_library target folder probe)
  find_path(${target}_dir ${probe} PATHS /usr/include NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH)
  if(NOT ${target}_dir)
    message(FATAL_ERROR "${probe} not found in /usr/include: install ${ARGN} (scripts/lib/packages.sh)")
  endif()
  set(links ${PROJECT_BINARY_DIR}/host-headers/${target})
  file(MAKE_DIRECTORY ${links})
  file(CREATE_LINK ${${target}_dir}/${folder} ${links}/${folder} SYMBOLIC)
  add_library(${target} INTERFACE)
  target_include_directories(${target} SYSTEM INTERFACE ${links})
endfunction()

birp_host_header_library(birp_cli11 CLI CLI/CLI.hpp libcli11-dev)
birp_host_header_library(birp_tomlplusplus toml++ toml++/toml.h libtomlplusplus-dev)
birp_host_header_library(birp_nlohmann_json nlohmann nlohmann/json.hpp nlohmann-json3-dev)
# Status-style results (toml::parse_result) instead of exceptions, like the rest of the runtime.
target_compile_definitions(birp_tomlplusplus INTERFACE TOML_HEADER_ONLY=1 TOML_EXCEPTIONS=0)
