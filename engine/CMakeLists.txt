# Algorithms layer: plain C++20 with Eigen and OpenCV, no Qt, no clocks, no threads.
file(GLOB VISGRASP_ALGO_SOURCES CONFIGURE_DEPENDS
     config/*.cpp control/*.cpp sim/*.cpp vision/*.cpp behavior/*.cpp)
add_library(visgrasp_algo STATIC ${VISGRASP_ALGO_SOURCES})
add_library(visgrasp::algo ALIAS visgrasp_algo)
target_compile_features(visgrasp_algo PUBLIC cxx_std_20)
target_include_directories(visgrasp_algo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(visgrasp_algo SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(visgrasp_algo PUBLIC Eigen3::Eigen ${OpenCV_LIBS} PRIVATE visgrasp::warnings)
# The renderer's row loops carry `#pragma omp simd` (vectorisation only: no OpenMP runtime);
# sqrt without errno and arithmetic without trapping (nothing reads either) lets selects replace
# their branches; no contraction into FMA, so its AVX-512/AVX2 clones compute what the baseline
# code does. None of these changes a result.
set_source_files_properties(sim/render.cpp PROPERTIES COMPILE_OPTIONS
  "-fopenmp-simd;-fno-math-errno;-fno-trapping-math;-ffp-contract=off")
target_include_directories(visgrasp_algo PUBLIC ${VISGRASP_GENERATED_DIR})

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
