# Google Benchmark binaries (make bench): single thread, medians reported.
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE visgrasp::algo benchmark::benchmark visgrasp::warnings)
endforeach()

# link_bench (robot link latency over a pty) needs the runtime library: Qt Core + SerialPort.
if(TARGET link_bench)
  target_link_libraries(link_bench PRIVATE visgrasp::runtime)
endif()
