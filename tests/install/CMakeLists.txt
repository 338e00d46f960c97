# The install as a user meets it: `cmake --install` into an empty prefix, the files it must hold,
# and a small project outside the tree that finds the package and links every component.
set(prefix ${CMAKE_CURRENT_BINARY_DIR}/prefix)
set(lib ${CMAKE_INSTALL_LIBDIR})
set(package ${lib}/cmake/birp/birpConfig.cmake ${lib}/cmake/birp/birpConfigVersion.cmake
            ${lib}/cmake/birp/birpTargets.cmake)
list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " emulator)

if(NOT BIRP_HOSTED)
  # Bare metal: the libraries that build there, and tests/mcu as the consumer, a firmware project
  # with its own startup code and linker script; ctest then runs its images on the emulator.
  add_test(NAME install.tree
    COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DPREFIX=${prefix}
            "-DEXPECT=include/birp/serial_chain.hpp;include/runtime/controller.hpp;${lib}/libbirp.a;${lib}/libbirp_runtime.a;${package}"
            "-DABSENT=include/runtime/robot_loop.hpp;include/drivers;${lib}/libbirp_drivers.a;bin"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/install_tree.cmake)
  set(images ${CMAKE_CURRENT_BINARY_DIR}/mcu)
  add_test(NAME mcu.images_build
    COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR}/tests/mcu -DBINARY=${images}
            -DPREFIX=${prefix} -DTOOLCHAIN=${CMAKE_TOOLCHAIN_FILE}
            "-DOPTIONS=-DBIRP_WERROR=${BIRP_WERROR}" -P ${CMAKE_CURRENT_SOURCE_DIR}/build_consumer.cmake)
  add_test(NAME mcu.checks COMMAND ${CMAKE_CROSSCOMPILING_EMULATOR} ${images}/birp_mcu_checks.elf)
  add_test(NAME mcu.footprint
           COMMAND ${CMAKE_CROSSCOMPILING_EMULATOR} ${images}/birp_mcu_footprint.elf)
  add_test(NAME mcu.footprint.no_heap_no_exceptions
    COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DIMAGE=${images}/birp_mcu_footprint.elf
            -P ${PROJECT_SOURCE_DIR}/tests/mcu/check_symbols.cmake)
  # The compact configuration, linked for 64 kB of flash and 128 kB of RAM (mcu.images_build
  # fails if it does not fit).
  add_test(NAME mcu.compact COMMAND ${CMAKE_CROSSCOMPILING_EMULATOR} ${images}/birp_mcu_compact.elf)
  add_test(NAME mcu.compact.no_heap_no_exceptions
    COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DIMAGE=${images}/birp_mcu_compact.elf
            -P ${PROJECT_SOURCE_DIR}/tests/mcu/check_symbols.cmake)
  set(image_tests mcu.checks mcu.footprint mcu.footprint.no_heap_no_exceptions mcu.compact
                  mcu.compact.no_heap_no_exceptions)
  set_tests_properties(install.tree PROPERTIES FIXTURES_SETUP birp_installed LABELS install)
  set_tests_properties(mcu.images_build PROPERTIES FIXTURES_REQUIRED birp_installed
                       FIXTURES_SETUP birp_mcu_images)
  set_tests_properties(${image_tests} PROPERTIES FIXTURES_REQUIRED birp_mcu_images)
  set_tests_properties(mcu.images_build ${image_tests} PROPERTIES LABELS "mcu;install" TIMEOUT 300)
  return()
endif()

set(expected
  include/birp/serial_chain.hpp include/runtime/controller.hpp include/runtime/robot_loop.hpp
  include/drivers/arm_master.hpp ${lib}/libbirp.a ${lib}/libbirp_runtime.a
  ${lib}/libbirp_runtime_loop.a ${lib}/libbirp_drivers_core.a ${lib}/libbirp_drivers.a
  ${package} bin/birp-runtime bin/birp-leader bin/birp-sim-arm etc/birp/birp-runtime.toml)
if(TARGET birp_cli)
  list(APPEND expected bin/birp)
endif()
add_test(NAME install.tree
  COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DPREFIX=${prefix} "-DEXPECT=${expected}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install_tree.cmake)

# A sanitized build's libraries need the sanitizers' runtime at the consumer's link too.
if(BIRP_SANITIZE)
  set(consumer_flags "-fsanitize=address,undefined")
endif()
add_test(NAME install.consumer_builds_and_runs
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          -DBINARY=${CMAKE_CURRENT_BINARY_DIR}/consumer -DPREFIX=${prefix}
          -DTOOLCHAIN=${CMAKE_TOOLCHAIN_FILE} "-DFLAGS=${consumer_flags}" -DTARGET=birp_consumer
          "-DEMULATOR=${emulator}" "-DEXPECT=left tool point at ready: .* m, sent as CAN FD"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/build_consumer.cmake)
set_tests_properties(install.tree PROPERTIES FIXTURES_SETUP birp_installed)
set_tests_properties(install.consumer_builds_and_runs PROPERTIES FIXTURES_REQUIRED birp_installed)
set_tests_properties(install.tree install.consumer_builds_and_runs PROPERTIES LABELS install)

# The Debian packages of this build, and the service's unit checked by systemd where it exists.
if(CMAKE_CROSSCOMPILING AND NOT BIRP_TARGET_PROCESSOR STREQUAL "aarch64")
  return()  # packages for amd64 (native) and arm64 (aarch64); the 32-bit build has none
endif()
set(packages ${CMAKE_CURRENT_BINARY_DIR}/packages)
add_test(NAME install.packages
  COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DOUT=${packages} -DCPACK=${CMAKE_CPACK_COMMAND}
          -DARCH=${BIRP_DEB_ARCHITECTURE} -DVERSION=${PROJECT_VERSION}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_packages.cmake)
add_test(NAME install.packages_unit_verifies
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/verify_unit.sh ${packages}/root)
set_tests_properties(install.packages PROPERTIES FIXTURES_SETUP birp_packages LABELS install)
set_tests_properties(install.packages_unit_verifies PROPERTIES FIXTURES_REQUIRED birp_packages
                     SKIP_RETURN_CODE 77 LABELS install)
