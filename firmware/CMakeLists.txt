# The robot's firmware core (docs/firmware.md): portable C11, no heap, no OS. The host's framing
# is the same code (engine/robot/protocol.cpp), and RobotEndpoint runs the robot side on it.
add_library(visgrasp_firmware STATIC src/vg_proto.c src/vg_robot.c)
add_library(visgrasp::firmware ALIAS visgrasp_firmware)
set_target_properties(visgrasp_firmware PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON
                      C_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
target_include_directories(visgrasp_firmware PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(visgrasp_firmware PRIVATE visgrasp::warnings)
