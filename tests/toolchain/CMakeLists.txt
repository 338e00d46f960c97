# The toolchain's CPU flags must survive a user's -DCMAKE_CXX_FLAGS: a scratch build of probe/
# with this tree's toolchain file and -DCMAKE_CXX_FLAGS=-O2 must produce an object for the right
# CPU and floating-point ABI, as its ELF header and ARM build attributes record them.
cmake_path(GET CMAKE_TOOLCHAIN_FILE STEM toolchain)
if(toolchain STREQUAL "cortex-m7")
  set(expect "Tag_CPU_arch: v7E-M" "Tag_FP_arch: FPv5/FP-D16" "Tag_ABI_VFP_args: VFP registers")
elseif(toolchain STREQUAL "cortex-m4f")
  set(expect "Tag_CPU_arch: v7E-M" "Tag_FP_arch: VFPv4-D16" "Tag_ABI_HardFP_use: SP only"
             "Tag_ABI_VFP_args: VFP registers")
elseif(toolchain STREQUAL "arm-linux-gnueabihf")
  set(expect "Tag_CPU_name: .7-A." "Tag_CPU_arch_profile: Application"
             "Tag_THUMB_ISA_use: Thumb-2" "Tag_FP_arch: VFPv3-D16" "Tag_ABI_VFP_args: VFP registers")
elseif(toolchain STREQUAL "aarch64-linux-gnu")
  # AArch64 objects carry no build attributes; the generic ARMv8-A ABI is all there is to check.
  set(expect "Machine: +AArch64")
else()
  set(expect "no expectations for toolchain '${toolchain}': add them to tests/toolchain")
endif()

add_test(NAME toolchain.cpu_flags_survive_cxx_flags
         COMMAND ${CMAKE_COMMAND} -DTOOLCHAIN_FILE=${CMAKE_TOOLCHAIN_FILE}
                 -DPROBE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/probe
                 -DSCRATCH_DIR=${CMAKE_CURRENT_BINARY_DIR}/probe-build -DREADELF=${CMAKE_READELF}
                 "-DEXPECT=${expect}" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cpu_flags.cmake)
set_tests_properties(toolchain.cpu_flags_survive_cxx_flags PROPERTIES LABELS toolchain)
