# Algorithms layer: plain C++20 with Eigen and OpenCV, no Qt, no clocks, no threads. One library
# per folder, each linking only those below it: config < control, vision < behavior < sim (the
# simulator runs the closed loop of behavior/closed_loop.h), so a call against that order fails
# to link. behavior includes nothing of sim: a frame's ground truth is a plain struct of
# config/types.h (tests/layers checks the includes too). The parameter tables (*/*_params.cpp) are declared in their folders and built
# into config: the one table every layer reads.
function(visgrasp_algo_library name)
  add_library(visgrasp_${name} STATIC ${ARGN})
  target_compile_features(visgrasp_${name} PUBLIC cxx_std_20)
  target_include_directories(visgrasp_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                             ${VISGRASP_GENERATED_DIR})
  target_include_directories(visgrasp_${name} SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(visgrasp_${name} PUBLIC Eigen3::Eigen ${OpenCV_LIBS}
                        PRIVATE visgrasp::warnings)
endfunction()
file(GLOB VISGRASP_PARAM_SOURCES CONFIGURE_DEPENDS
     config/*.cpp control/*_params.cpp vision/*_params.cpp behavior/*_params.cpp sim/*_params.cpp)
visgrasp_algo_library(config ${VISGRASP_PARAM_SOURCES})
foreach(folder control vision behavior sim)
  file(GLOB sources CONFIGURE_DEPENDS ${folder}/*.cpp)
  list(FILTER sources EXCLUDE REGEX "_params\\.cpp$")
  visgrasp_algo_library(${folder} ${sources})
endforeach()
target_link_libraries(visgrasp_control PUBLIC visgrasp_config)
target_link_libraries(visgrasp_vision PUBLIC visgrasp_config)
target_link_libraries(visgrasp_behavior PUBLIC visgrasp_control visgrasp_vision)
target_link_libraries(visgrasp_sim PUBLIC visgrasp_behavior)
add_library(visgrasp_algo INTERFACE)
add_library(visgrasp::algo ALIAS visgrasp_algo)
target_link_libraries(visgrasp_algo INTERFACE visgrasp_sim)
# The renderer's row loops carry `#pragma omp simd` (vectorisation only: no OpenMP runtime);
# sqrt without errno and arithmetic without trapping (nothing reads either) lets selects replace
# their branches; no contraction into FMA, so its AVX-512/AVX2 clones compute what the baseline
# code does. None of these changes a result.
set_source_files_properties(sim/render.cpp PROPERTIES COMPILE_OPTIONS
  "-fopenmp-simd;-fno-math-errno;-fno-trapping-math;-ffp-contract=off")

# Runtime layer: Qt Core + Qt SerialPort (threads, serial link, frame sources, recording).
file(GLOB VISGRASP_RUNTIME_SOURCES CONFIGURE_DEPENDS runtime/*.cpp robot/*.cpp)
add_library(visgrasp_runtime STATIC ${VISGRASP_RUNTIME_SOURCES})
add_library(visgrasp::runtime ALIAS visgrasp_runtime)
set_target_properties(visgrasp_runtime PROPERTIES AUTOMOC ON LINKER_LANGUAGE CXX)
target_link_libraries(visgrasp_runtime PUBLIC visgrasp::algo visgrasp::firmware Qt6::Core Qt6::SerialPort
                      PRIVATE visgrasp::warnings)

# Headless command line: each subcommand lives in its own cmd_*.cpp and registers itself.
file(GLOB VISGRASP_CLI_SOURCES CONFIGURE_DEPENDS cli/*.cpp)
add_executable(visgrasp-cli ${VISGRASP_CLI_SOURCES})
set_target_properties(visgrasp-cli PROPERTIES AUTOMOC ON)
target_link_libraries(visgrasp-cli PRIVATE visgrasp::runtime visgrasp::plot visgrasp::warnings)
