# Images for QEMU's MPS2 boards (mps2.ld): libbirp's core checks, the runtime's Controller in the
# CURI default configuration (the footprint) and in the compact one, and a baseline holding
# everything of those but libbirp and the runtime. A firmware project as a user writes one: built out of tree against
# an installed bare-metal birp (find_package), by the install tests of the cortex-m presets
# (tests/install/CMakeLists.txt), which also run the images.
cmake_minimum_required(VERSION 3.25)
project(birp_mcu_images LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
find_package(birp 0.1 REQUIRED COMPONENTS birp runtime)
set(birp_source_dir ${CMAKE_CURRENT_SOURCE_DIR}/../..)
option(BIRP_WERROR "Treat compiler warnings as errors" OFF)
include(${birp_source_dir}/cmake/BirpWarnings.cmake)

# The reset path, linked into every image; --undefined pulls the vector table out of the archive.
add_library(birp_mcu_runtime STATIC startup.cpp semihosting.cpp console.cpp)
target_link_libraries(birp_mcu_runtime PRIVATE birp_warnings)
set(linker_script ${CMAKE_CURRENT_SOURCE_DIR}/mps2.ld)
target_link_options(birp_mcu_runtime INTERFACE -nostartfiles -T ${linker_script}
                    -Wl,--undefined=birp_vector_table)
set_property(TARGET birp_mcu_runtime APPEND PROPERTY INTERFACE_LINK_DEPENDS ${linker_script})

function(birp_mcu_image name)
  add_executable(${name} ${ARGN})
  set_target_properties(${name} PROPERTIES SUFFIX .elf)
  target_link_libraries(${name} PRIVATE birp::birp birp_mcu_runtime birp_warnings)
  target_link_options(${name} PRIVATE -Wl,-Map=$<TARGET_FILE:${name}>.map)
endfunction()

# Both images read the golden D = 3 model blob, compiled in.
include(embed_golden_blob.cmake)
birp_embed_golden_blob(model_v1_d3 ${CMAKE_CURRENT_BINARY_DIR}/generated)

birp_mcu_image(birp_mcu_checks checks_main.cpp check.cpp product_of_experts_check.cpp
               pose_product_check.cpp
               tracking_check.cpp inverse_kinematics_check.cpp model_blob_check.cpp
               controller_precision_check.cpp)
target_link_libraries(birp_mcu_checks PRIVATE birp::runtime)
target_include_directories(birp_mcu_checks PRIVATE ${birp_source_dir}/tests/support
                           ${CMAKE_CURRENT_BINARY_DIR}/generated)

birp_mcu_image(birp_mcu_baseline baseline_main.cpp)
target_include_directories(birp_mcu_baseline PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
# A Controller image and its sizes against the baseline's, printed by the build.
string(REGEX REPLACE "nm$" "size" size_tool "${CMAKE_NM}")
function(birp_mcu_controller_image name source configuration)
  birp_mcu_image(${name} ${source})
  target_link_libraries(${name} PRIVATE birp::runtime)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
  add_dependencies(${name} birp_mcu_baseline)
  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DSIZE=${size_tool} -DIMAGE=$<TARGET_FILE:${name}>
            -DBASELINE=$<TARGET_FILE:birp_mcu_baseline> "-DCONFIGURATION=${configuration}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/print_sizes.cmake
    VERBATIM)
endfunction()

birp_mcu_controller_image(birp_mcu_footprint footprint_main.cpp "CURI default configuration")

# The compact configuration as its firmware would build it for a part with 64 kB of flash and
# 128 kB of RAM: the link enforces both (mps2.ld). -O2 rather than the build's -O3, which does
# not fit (74 kB of text on the M7); -Os is smaller still but runs twice the instructions per
# cycle, Eigen's fixed-size kernels no longer inlined.
birp_mcu_controller_image(birp_mcu_compact compact_main.cpp "compact configuration")
target_compile_options(birp_mcu_compact PRIVATE -O2)
target_link_options(birp_mcu_compact PRIVATE -Wl,--defsym=birp_code_length=64K
                    -Wl,--defsym=birp_ram_length=128K)
