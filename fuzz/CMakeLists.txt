# odosil fuzz targets (issue #9): libFuzzer, coverage-guided, with ASan + UBSan. A build of
# its own, with clang, not part of the gcc host build:
#
#   CC=clang CXX=clang++ cmake -S fuzz -B build/fuzz -G Ninja && cmake --build build/fuzz
#   scripts/fuzz                 bounded run of every target (the test suite's, ~1 min)
#   scripts/fuzz --long 3600     one hour per target
#
# Targets (each a libFuzzer binary in build/fuzz/, corpus in fuzz/corpus/<target>/):
#   fuzz_canrx      CAN receive + E2E checks (firmware/src/canrx.c, e2e.c)
#   fuzz_git        tachometer processing on arbitrary capture registers (git.c)
#   fuzz_odo_step   odo_init + odo_step on arbitrary HAL inputs (the whole core)
#   fuzz_runner     the SIL runner's event-stream reader and decoders (odosil_fw_runner.c)
#   fuzz_plant_input  the plant's input parser on arbitrary plant_input.json bytes (input*.cpp)
cmake_minimum_required(VERSION 3.20)
project(odosil_fuzz LANGUAGES C CXX)
if(NOT CMAKE_C_COMPILER_ID STREQUAL "Clang" OR NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "fuzz/: libFuzzer needs clang (configure with CC=clang CXX=clang++)")
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(ODOSIL_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/..)
set(FW ${ODOSIL_ROOT}/firmware)

# The generated LCM types, as in the host build (ODOSIL_SANITIZE keeps its one documented
# exemption for the generated code).
set(ODOSIL_SANITIZE ON)
find_program(LCM_GEN lcm-gen HINTS ${ODOSIL_ROOT}/.venv/bin)
include(${ODOSIL_ROOT}/cmake/LcmTypes.cmake)
set(_lcm ${ODOSIL_ROOT}/interfaces/lcm)
odosil_lcm_types(DEFINITIONS ${_lcm}/header_t.lcm ${_lcm}/tick_t.lcm ${_lcm}/git_edges_t.lcm
  ${_lcm}/can_frame_t.lcm ${_lcm}/balise_t.lcm ${_lcm}/truth_t.lcm ${_lcm}/odo_report_t.lcm ${_lcm}/lockstep_t.lcm)

# Instrumentation: coverage for libFuzzer on every library, the fuzzer main on the targets.
set(FUZZ_SAN -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
set(FUZZ_LINK -fsanitize=fuzzer,address,undefined)
# (the generated code's one UBSan exemption, cmake/LcmTypes.cmake, must come after FUZZ_SAN;
#  spelled differently so that CMake does not drop it as a duplicate)
target_compile_options(odosil_lcmtypes_c PRIVATE ${FUZZ_SAN} -fno-sanitize=nonnull-attribute,nullability-arg)

# The firmware core with the flags of the product build that matter for its numbers.
add_library(fz_odo_core STATIC
  ${FW}/src/odo.c ${FW}/src/odo_axles.c ${FW}/src/odo_report.c ${FW}/src/odo_frames.c
  ${FW}/src/odo_params.c ${FW}/src/git.c ${FW}/src/e2e.c
  ${FW}/src/canrx.c ${FW}/src/scmt.c ${FW}/src/ins.c ${FW}/src/ins_unaided.c ${FW}/src/algo.c)
target_include_directories(fz_odo_core PUBLIC ${FW}/include ${FW}/config ${FW}/src)
target_compile_options(fz_odo_core PRIVATE -std=c99 -ffp-contract=off ${FUZZ_SAN})

add_library(fz_sil_port STATIC ${FW}/ports/sil/odo_sil_port.c ${FW}/ports/sil/odo_sil_params.c
  ${FW}/ports/sil/odo_hal_trace_writer.c ${FW}/ports/trace/odo_trace.c)
target_include_directories(fz_sil_port PUBLIC ${FW}/ports/sil ${FW}/ports/trace)
target_link_libraries(fz_sil_port PUBLIC fz_odo_core m)
target_compile_options(fz_sil_port PRIVATE ${FUZZ_SAN})

function(odosil_fuzz_target name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${FUZZ_SAN} -Wall -Wextra)
  target_link_options(${name} PRIVATE ${FUZZ_LINK})
endfunction()

odosil_fuzz_target(fuzz_canrx fuzz_canrx.c)
target_link_libraries(fuzz_canrx PRIVATE fz_odo_core m)
odosil_fuzz_target(fuzz_git fuzz_git.c)
target_link_libraries(fuzz_git PRIVATE fz_odo_core m)
odosil_fuzz_target(fuzz_odo_step fuzz_odo_step.c)
target_link_libraries(fuzz_odo_step PRIVATE fz_odo_core m)

# The runner's main() under another name, called by the target.
odosil_fuzz_target(fuzz_runner fuzz_runner.c ${FW}/ports/sil/odosil_fw_runner.c
  ${FW}/ports/sil/sil_lcm_input.c ${FW}/ports/sil/sil_lcm_udpm.c ${FW}/ports/sil/sil_lcm_filter.c
  ${FW}/ports/sil/sil_lcm_fifo.c ${FW}/ports/sil/sil_lcm_wire.c ${FW}/ports/sil/sil_socketcan.c)
set_source_files_properties(${FW}/ports/sil/odosil_fw_runner.c PROPERTIES COMPILE_DEFINITIONS "main=odosil_fw_runner_main")
target_link_libraries(fuzz_runner PRIVATE fz_sil_port odosil_lcmtypes_c PkgConfig::LCM m)

# The plant's input parser with the geometry and irregularity checks it runs at parse time
# (the shipped sources, built here with the fuzz instrumentation).
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)
set(PLANT ${ODOSIL_ROOT}/plant)
add_executable(fuzz_plant_input fuzz_plant_input.cpp ${PLANT}/src/input.cpp ${PLANT}/src/input_vehicle.cpp
  ${PLANT}/src/input_track.cpp ${PLANT}/src/input_driver.cpp ${PLANT}/src/input_sensors.cpp ${PLANT}/src/track.cpp
  ${PLANT}/src/track_geometry.cpp ${PLANT}/src/track_irregularity.cpp ${PLANT}/src/prng.cpp
  ${PLANT}/src/radar.cpp ${PLANT}/src/e2e_crc8.cpp)
set_target_properties(fuzz_plant_input PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_include_directories(fuzz_plant_input PRIVATE ${PLANT}/include)
target_compile_options(fuzz_plant_input PRIVATE ${FUZZ_SAN} -Wall -Wextra -ffp-contract=off)
target_link_options(fuzz_plant_input PRIVATE ${FUZZ_LINK})
target_link_libraries(fuzz_plant_input PRIVATE odosil_lcmtypes_cpp Eigen3::Eigen nlohmann_json::nlohmann_json)
