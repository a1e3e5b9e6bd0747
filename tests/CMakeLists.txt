# One test executable per engine/gui area; every GoogleTest case is discovered by ctest.
include(GoogleTest)

# The CLI's path and the test data folder, in a generated header (tests/test_paths.h includes it).
file(GENERATE OUTPUT "${VISGRASP_GENERATED_DIR}/visgrasp_test_paths.h" CONTENT
"#pragma once
#define VISGRASP_CLI_PATH \"$<TARGET_FILE:visgrasp-cli>\"
#define VISGRASP_TEST_DATA_DIR \"${CMAKE_CURRENT_SOURCE_DIR}/data\"
")

# visgrasp_add_test_dir(NAME DIR LIBS...): all DIR/*.cpp into test executable NAME.
function(visgrasp_add_test_dir name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main visgrasp::warnings)
  if(name STREQUAL "cli_tests")
    add_dependencies(${name} visgrasp-cli)  # runs the real binary
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endfunction()

visgrasp_add_test_dir(config_tests config visgrasp::algo)
visgrasp_add_test_dir(control_tests control visgrasp::algo)
visgrasp_add_test_dir(sim_tests sim visgrasp::algo)
visgrasp_add_test_dir(vision_tests vision visgrasp::algo)
visgrasp_add_test_dir(behavior_tests behavior visgrasp::algo)
visgrasp_add_test_dir(robot_tests robot visgrasp::runtime)
visgrasp_add_test_dir(runtime_tests runtime visgrasp::runtime)
visgrasp_add_test_dir(engine_tests engine visgrasp::runtime)
visgrasp_add_test_dir(cli_tests cli visgrasp::runtime)
visgrasp_add_test_dir(gui_tests gui visgrasp::plot visgrasp::app Qt6::Test)
if(TARGET gui_tests AND TARGET visgrasp)
  # window_signals_test.cpp runs the real window binary.
  target_compile_definitions(gui_tests PRIVATE VISGRASP_GUI_PATH="$<TARGET_FILE:visgrasp>")
  add_dependencies(gui_tests visgrasp)
endif()

# The firmware core: its host tests (firmware/), and its fuzz test with the C core itself compiled
# under ASan + UBSan, so the sanitizers run on it in every build (a few seconds).
visgrasp_add_test_dir(firmware_tests firmware visgrasp::runtime)
add_executable(firmware_fuzz_tests firmware/fuzz/core_fuzz_test.cpp
               ${PROJECT_SOURCE_DIR}/firmware/src/vg_proto.c
               ${PROJECT_SOURCE_DIR}/firmware/src/vg_robot.c)
set_target_properties(firmware_fuzz_tests PROPERTIES C_STANDARD 11 C_EXTENSIONS OFF)
target_include_directories(firmware_fuzz_tests PRIVATE ${PROJECT_SOURCE_DIR}/firmware/src)
target_compile_options(firmware_fuzz_tests PRIVATE -fsanitize=address,undefined
                       -fno-sanitize-recover=all -fno-omit-frame-pointer)
target_link_options(firmware_fuzz_tests PRIVATE -fsanitize=address,undefined)
target_link_libraries(firmware_fuzz_tests PRIVATE GTest::gtest_main visgrasp::warnings)
gtest_discover_tests(firmware_fuzz_tests DISCOVERY_TIMEOUT 60)

# The algorithm layers (engine/CMakeLists.txt), each with the folders it may use: the one order
# both checks below hold.
set(VISGRASP_LAYER_ORDER
    "config" "control:config" "vision:config" "behavior:control,vision,config"
    "sim:behavior,control,vision,config")
# No library calls one above or beside it (each entry name=library[:allowed]). The second test
# gives control no dependency at all and must find its calls into config: the check can fail.
set(VISGRASP_LAYERS "")
foreach(entry IN LISTS VISGRASP_LAYER_ORDER)
  string(REGEX REPLACE "^([a-z]+)" "\\1=$<TARGET_FILE:visgrasp_\\1>" entry "${entry}")
  list(APPEND VISGRASP_LAYERS "${entry}")
endforeach()
list(JOIN VISGRASP_LAYERS "|" VISGRASP_LAYERS)
add_test(NAME Layers.NoLibraryCallsOneAboveOrBesideIt
         COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} "-DLAYERS=${VISGRASP_LAYERS}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers.cmake)
string(REPLACE "control=$<TARGET_FILE:visgrasp_control>:config"
       "control=$<TARGET_FILE:visgrasp_control>" VISGRASP_LAYERS_BROKEN "${VISGRASP_LAYERS}")
add_test(NAME Layers.ACallAgainstTheOrderIsFound
         COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} "-DLAYERS=${VISGRASP_LAYERS_BROKEN}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers.cmake)
set_tests_properties(Layers.ACallAgainstTheOrderIsFound PROPERTIES WILL_FAIL TRUE)
# The same order for the includes: no folder includes a header of one above or beside it (a
# header-only use links, so the symbols cannot show it). The second gives behavior no folder below
# it and must find its includes of control, vision and config.
list(JOIN VISGRASP_LAYER_ORDER "|" VISGRASP_INCLUDE_LAYERS)
add_test(NAME Layers.NoFolderIncludesOneAboveOrBesideIt
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}/engine "-DLAYERS=${VISGRASP_INCLUDE_LAYERS}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_includes.cmake)
string(REPLACE "behavior:control,vision,config" "behavior" VISGRASP_INCLUDE_LAYERS_BROKEN
       "${VISGRASP_INCLUDE_LAYERS}")
add_test(NAME Layers.AnIncludeAgainstTheOrderIsFound
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}/engine
                 "-DLAYERS=${VISGRASP_INCLUDE_LAYERS_BROKEN}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_includes.cmake)
set_tests_properties(Layers.AnIncludeAgainstTheOrderIsFound PROPERTIES WILL_FAIL TRUE)
