# The robot's firmware core (docs/firmware.md): portable C11, no heap, no OS. The host's framing
# is the same code (engine/robot/protocol.cpp), and RobotEndpoint runs the robot side on it.
add_library(visgrasp_firmware STATIC src/vg_proto.c src/vg_robot.c)
add_library(visgrasp::firmware ALIAS visgrasp_firmware)
set_target_properties(visgrasp_firmware PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON
                      C_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
target_include_directories(visgrasp_firmware PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(visgrasp_firmware PRIVATE visgrasp::warnings)

# The cross-builds (Cortex-M0+, ATmega328P) with their size goals; skipped (exit 77) only when
# no cross compiler is installed (scripts/install-deps installs both).
add_test(NAME firmware_cross_build
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cross-build ${CMAKE_CURRENT_BINARY_DIR}/cross)
set_tests_properties(firmware_cross_build PROPERTIES SKIP_RETURN_CODE 77)
