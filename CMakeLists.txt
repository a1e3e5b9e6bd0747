cmake_minimum_required(VERSION 3.25)
project(visgrasp VERSION 0.1.0 LANGUAGES C CXX)

# visgrasp: vision-guided grasping for a mobile manipulator (IBVS, after a 2006 thesis).
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
option(VISGRASP_WERROR "Treat warnings in our own targets as errors" OFF)
option(VISGRASP_BUILD_BENCH "Build the Google Benchmark binaries" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d aruco)
find_package(Qt6 REQUIRED COMPONENTS Core SerialPort Gui Widgets Charts LinguistTools Test)
find_package(GTest REQUIRED)

# Warnings for our own targets only (third-party headers are SYSTEM includes).
add_library(visgrasp_warnings INTERFACE)
target_compile_options(visgrasp_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${VISGRASP_WERROR}>:-Werror>)
add_library(visgrasp::warnings ALIAS visgrasp_warnings)

set(VISGRASP_RESOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/resources")
# The source tree's paths and the version live in one generated header that only the files that
# use them include (not a definition on every compile line: the rest of the build stays the same
# from one checkout to another, so a compiler cache shares it across worktrees).
set(VISGRASP_GENERATED_DIR "${CMAKE_BINARY_DIR}/generated")
configure_file(engine/visgrasp_paths.h.in "${VISGRASP_GENERATED_DIR}/visgrasp_paths.h" @ONLY)

enable_testing()
add_subdirectory(firmware)
add_subdirectory(engine)
add_subdirectory(gui)
add_subdirectory(tests)
if(VISGRASP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
