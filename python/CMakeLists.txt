# The Python module `birp` (pybind11): bindings over offline/, libbirp and the runtime's
# controller; no algorithm of its own. Built for the Debian python3 unless a Python3_EXECUTABLE is
# given; `cmake --install` puts it in that interpreter's site-packages for the install prefix.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 QUIET COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 QUIET CONFIG)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  set(birp_python_missing "the Python module needs python3-dev and pybind11-dev (Debian: apt-get "
                          "install python3-dev pybind11-dev)")
  if(BIRP_BUILD_PYTHON STREQUAL "AUTO")
    message(STATUS "birp: ${birp_python_missing}: not built (BIRP_BUILD_PYTHON=AUTO)")
    return()
  endif()
  message(FATAL_ERROR "${birp_python_missing}, or -DBIRP_BUILD_PYTHON=OFF")
endif()
message(STATUS "birp: the Python module for ${Python3_EXECUTABLE} (${Python3_VERSION})")

pybind11_add_module(birp_python MODULE
  src/controller_binding.cpp
  src/demonstrations_binding.cpp
  src/generation_binding.cpp
  src/kinematics_binding.cpp
  src/model_binding.cpp
  src/module.cpp
  src/numpy_arrays.cpp
  src/robot_setup.cpp
  src/status_error.cpp
  src/task_argument.cpp)
target_link_libraries(birp_python PRIVATE birp_offline birp_runtime birp_warnings)
# The static libraries go into a shared object.
set_target_properties(birp birp_offline birp_runtime PROPERTIES POSITION_INDEPENDENT_CODE ON)
set_target_properties(birp_python PROPERTIES OUTPUT_NAME birp
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)

# site-packages relative to the install prefix, as this interpreter sees it (Debian: /usr/local ->
# lib/python3.X/dist-packages, /usr -> lib/python3/dist-packages).
execute_process(
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/site_packages.py ${CMAKE_INSTALL_PREFIX}
  OUTPUT_VARIABLE birp_site_packages OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
set(BIRP_PYTHON_INSTALL_DIR ${birp_site_packages} CACHE STRING
    "Where `cmake --install` puts the Python module, relative to the prefix")
install(TARGETS birp_python LIBRARY DESTINATION ${BIRP_PYTHON_INSTALL_DIR} COMPONENT python)

# pytest, one ctest per file (label python): the module from this build tree, compared with the
# `birp` tool of the same build.
if(BIRP_BUILD_TESTS)
  file(GLOB birp_python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test_file ${birp_python_tests})
    get_filename_component(name ${test_file} NAME_WE)
    string(REPLACE "test_" "" name ${name})
    add_test(NAME python.${name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file})
    set_tests_properties(python.${name} PROPERTIES LABELS python ENVIRONMENT
      "PYTHONPATH=${CMAKE_BINARY_DIR}/python;BIRP_CLI=$<TARGET_FILE:birp_cli>;BIRP_SHARED_DIR=${BIRP_SHARED_DIR};BIRP_BUILD_DIR=${CMAKE_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()
