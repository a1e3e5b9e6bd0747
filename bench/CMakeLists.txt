# Google Benchmark binaries (make bench): single thread, medians reported.
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE visgrasp::algo benchmark::benchmark visgrasp::warnings)
endforeach()

# link_bench (robot link latency over a pty) needs the runtime library: Qt Core + SerialPort.
foreach(t link_bench link_gap_bench)
  if(TARGET ${t})
    target_link_libraries(${t} PRIVATE visgrasp::runtime)
  endif()
endforeach()

# vision_bench compares the detector with AprilTag 3 (Debian libapriltag-dev, linked to this
# benchmark only) and OpenCV ArUco (opencv_aruco, which the board calibration uses too).
if(TARGET vision_bench)
  find_library(APRILTAG_LIBRARY apriltag REQUIRED)
  find_path(APRILTAG_INCLUDE_DIR apriltag/apriltag.h REQUIRED)
  target_include_directories(vision_bench SYSTEM PRIVATE ${APRILTAG_INCLUDE_DIR})
  target_link_libraries(vision_bench PRIVATE ${APRILTAG_LIBRARY})
  target_compile_definitions(vision_bench PRIVATE
    VISGRASP_OUTSIDE_SUBSETS="${PROJECT_SOURCE_DIR}/tests/data/vision_dev:${PROJECT_SOURCE_DIR}/tests/data/second_set")
endif()

# window_bench: the window's CPU per second of the demo (docs/gui.md), needs the window library.
if(TARGET window_bench)
  if(TARGET visgrasp_app)
    target_link_libraries(window_bench PRIVATE visgrasp::app)
  else()
    set_target_properties(window_bench PROPERTIES EXCLUDE_FROM_ALL ON)
  endif()
endif()
