# odosil firmware: the portable core (odo_core), the host SIL port and runner, the
# Cortex-M4F image, and the static checks of the core (as ctest tests).
#
#   host:   odo_core, odo_sil_port, odosil-fw-runner; tests fw_cppcheck_misra, fw_no_heap_stdio, fw_m4f_build
#   cross:  odo_core, odo-m4f.elf (+ size report)

set(ODO_CORE_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/src/odo.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/odo_axles.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/odo_report.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/odo_frames.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/odo_params.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/git.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/e2e.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/canrx.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/scmt.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/ins.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/ins_unaided.c
  ${CMAKE_CURRENT_SOURCE_DIR}/src/algo.c)

# The core's flags (also reported by odosil-fw-runner --version).
set(ODO_CORE_FLAGS -std=c99 -O2 -Wall -Wextra -Wconversion -Wshadow -Wstrict-prototypes
    -Wpedantic -Werror -ffp-contract=off)
# Test only: a 1-ulp change in one SCMT computation (tests/e2e/test_vectors.py builds it in
# a folder of its own); it shows in the flags that odosil-fw-runner --version reports.
option(ODO_TEST_PERTURB "test only: perturb one SCMT computation by 1 ulp" OFF)
if(ODO_TEST_PERTURB)
  list(APPEND ODO_CORE_FLAGS -DODO_TEST_PERTURB=1)
endif()
# Test only: the core with floating-point contraction (fused multiply-add) allowed, to show
# what -ffp-contract=off is for (firmware/README.md, "Processor in the loop": the Cortex-M4F
# build then fuses a*b+c into VFMA and differs from the host build on every golden vector).
option(ODO_TEST_FP_CONTRACT "test only: build the core with -ffp-contract=fast" OFF)
if(ODO_TEST_FP_CONTRACT)
  list(REMOVE_ITEM ODO_CORE_FLAGS -ffp-contract=off)
  list(APPEND ODO_CORE_FLAGS -ffp-contract=fast)
endif()

add_library(odo_core STATIC ${ODO_CORE_SOURCES})
target_include_directories(odo_core
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/config
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_options(odo_core PRIVATE ${ODO_CORE_FLAGS})
if(CMAKE_CROSSCOMPILING)
  # the stack bound of odo_step (odosil bench firmware) reads the core's .su files
  target_compile_options(odo_core PRIVATE -fstack-usage)
endif()
set_target_properties(odo_core PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)

if(CMAKE_CROSSCOMPILING)
  add_subdirectory(ports/cortex-m4f)
  add_subdirectory(ports/cortex-m4f-qemu)
  return()
endif()

# ---- host SIL port and runner ----
add_library(odo_sil_port STATIC
  ${CMAKE_CURRENT_SOURCE_DIR}/ports/sil/odo_sil_port.c
  ${CMAKE_CURRENT_SOURCE_DIR}/ports/sil/odo_sil_params.c
  ${CMAKE_CURRENT_SOURCE_DIR}/ports/sil/odo_hal_trace_writer.c
  ${CMAKE_CURRENT_SOURCE_DIR}/ports/trace/odo_trace.c)
target_include_directories(odo_sil_port PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/ports/sil
  ${CMAKE_CURRENT_SOURCE_DIR}/ports/trace)
target_link_libraries(odo_sil_port PUBLIC odo_core m)
target_compile_options(odo_sil_port PRIVATE -Wall -Wextra -Werror)
set_target_properties(odo_sil_port PROPERTIES C_STANDARD 99)

string(JOIN " " ODO_CORE_FLAGS_STR ${ODO_CORE_FLAGS})
add_executable(odosil-fw-runner ${CMAKE_CURRENT_SOURCE_DIR}/ports/sil/odosil_fw_runner.c
  ${CMAKE_CURRENT_SOURCE_DIR}/ports/sil/sil_socketcan.c)
# the runner's live LCM input (sil_lcm_input.h), a library of its own for its native test
add_library(odo_sil_lcm_input STATIC
  ${CMAKE_CURRENT_SOURCE_DIR}/ports/sil/sil_lcm_input.c ${CMAKE_CURRENT_SOURCE_DIR}/ports/sil/sil_lcm_udpm.c
  ${CMAKE_CURRENT_SOURCE_DIR}/ports/sil/sil_lcm_filter.c ${CMAKE_CURRENT_SOURCE_DIR}/ports/sil/sil_lcm_fifo.c
  ${CMAKE_CURRENT_SOURCE_DIR}/ports/sil/sil_lcm_wire.c)
target_include_directories(odo_sil_lcm_input PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/ports/sil)
target_link_libraries(odo_sil_lcm_input PUBLIC odosil_lcmtypes_c PkgConfig::LCM)
target_compile_options(odo_sil_lcm_input PRIVATE -Wall -Wextra -Werror)
set_target_properties(odo_sil_lcm_input PROPERTIES C_STANDARD 99)
target_link_libraries(odosil-fw-runner PRIVATE odo_sil_port odo_sil_lcm_input odosil_lcmtypes_c PkgConfig::LCM)
target_compile_options(odosil-fw-runner PRIVATE -Wall -Wextra -Werror)
target_compile_definitions(odosil-fw-runner PRIVATE
  "ODO_COMPILER=\"gcc ${CMAKE_C_COMPILER_VERSION}\""
  "ODO_CORE_FLAGS=\"${ODO_CORE_FLAGS_STR}\"")

# Test only: a defect planted in the SIL runner (not the core) for the test that
# `odosil falsify` finds it (tests/harness/test_falsify.py builds it in a folder of
# its own); it shows in the flags that odosil-fw-runner --version reports.
option(ODO_TEST_PLANTED_DEFECT "test only: narrow the INS/GIT distance interval in the runner" OFF)
if(ODO_TEST_PLANTED_DEFECT)
  target_compile_definitions(odosil-fw-runner PRIVATE ODO_TEST_PLANTED_DEFECT=1)
endif()

# ---- static checks of the core ----
find_program(CPPCHECK cppcheck)
set(ODO_MISRA_ADDON /usr/lib/x86_64-linux-gnu/cppcheck/addons/misra.py)
if(CPPCHECK AND EXISTS ${ODO_MISRA_ADDON})
  add_test(NAME fw_cppcheck_misra
    COMMAND ${CMAKE_COMMAND}
      -DCPPCHECK=${CPPCHECK} -DADDON=${ODO_MISRA_ADDON}
      -DSRC=${CMAKE_CURRENT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cppcheck
      -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/cppcheck_misra.cmake)
endif()
add_test(NAME fw_no_heap_stdio
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_CURRENT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/no_heap_stdio.cmake)
find_program(ARM_GCC arm-none-eabi-gcc)
if(ARM_GCC)
  add_test(NAME fw_m4f_build
    COMMAND ${CMAKE_COMMAND}
      -DSRC=${CMAKE_SOURCE_DIR} -DBIN=${CMAKE_BINARY_DIR}/cortex-m4f
      -DGENERATOR=${CMAKE_GENERATOR}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/m4f_build.cmake)
  set_tests_properties(fw_m4f_build PROPERTIES TIMEOUT 300)
endif()
