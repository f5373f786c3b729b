# Firmware unit tests (cmocka): one test file per core source file, a fake HAL, the runner
# end to end, and the runner's live LCM input against liblcm.
pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)

set(FW_SRC ${CMAKE_SOURCE_DIR}/firmware/src)
# The tests are held to warnings-as-errors too (not the core's full MISRA-style set).
set(FW_TEST_WARNINGS -Wall -Wextra -Werror -Wno-unused-parameter)
add_library(fw_fake_hal STATIC fake_hal.c)
target_link_libraries(fw_fake_hal PUBLIC odo_core m)
set_target_properties(fw_fake_hal PROPERTIES C_STANDARD 99)

foreach(t e2e git canrx odo_params odo scmt ins hostile_hal)
  add_executable(test_fw_${t} test_${t}.c)
  target_include_directories(test_fw_${t} PRIVATE ${FW_SRC})
  # the fake HAL is bound at link time, like a port
  target_link_libraries(test_fw_${t} PRIVATE odo_core fw_fake_hal PkgConfig::CMOCKA m)
  set_target_properties(test_fw_${t} PROPERTIES C_STANDARD 99)
  target_compile_options(test_fw_${t} PRIVATE ${FW_TEST_WARNINGS})
  add_test(NAME fw_${t} COMMAND test_fw_${t})
endforeach()

add_executable(test_fw_runner test_runner.c)
target_link_libraries(test_fw_runner PRIVATE odosil_lcmtypes_c PkgConfig::LCM PkgConfig::CMOCKA m)
target_compile_options(test_fw_runner PRIVATE ${FW_TEST_WARNINGS})
add_dependencies(test_fw_runner odosil-fw-runner)
add_test(NAME fw_runner COMMAND test_fw_runner $<TARGET_FILE:odosil-fw-runner> ${CMAKE_CURRENT_BINARY_DIR}/runner_work)

# the runner's live LCM input against liblcm's own publisher (udpm:// on the loopback)
add_executable(test_fw_sil_lcm_input test_sil_lcm_input.c)
target_link_libraries(test_fw_sil_lcm_input PRIVATE odo_sil_lcm_input odosil_lcmtypes_c PkgConfig::LCM PkgConfig::CMOCKA)
target_compile_options(test_fw_sil_lcm_input PRIVATE ${FW_TEST_WARNINGS})
add_test(NAME fw_sil_lcm_input COMMAND test_fw_sil_lcm_input)
set_tests_properties(fw_sil_lcm_input PROPERTIES TIMEOUT 60)
