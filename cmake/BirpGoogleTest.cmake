# GoogleTest for the suites. Native builds use Debian's packaged libraries; cross builds compile
# Debian's sources (package googletest) with the target's compiler, as the packaged libraries are
# the host's. Either way the targets are GTest::gtest and GTest::gtest_main.
if(CMAKE_CROSSCOMPILING)
  set(BIRP_GOOGLETEST_SOURCE_DIR /usr/src/googletest CACHE PATH "GoogleTest sources for cross builds")
  set(BUILD_GMOCK OFF CACHE BOOL "GoogleMock is not used" FORCE)
  set(INSTALL_GTEST OFF CACHE BOOL "Nothing is installed from a cross build" FORCE)
  add_subdirectory(${BIRP_GOOGLETEST_SOURCE_DIR} ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL
                   SYSTEM)
else()
  find_package(GTest REQUIRED)
endif()
