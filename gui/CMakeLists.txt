# Plot library: Qt Charts figures shared by the window and by visgrasp-cli's PNG figures.
file(GLOB VISGRASP_PLOT_SOURCES CONFIGURE_DEPENDS plot/*.cpp)
add_library(visgrasp_plot STATIC ${VISGRASP_PLOT_SOURCES})
add_library(visgrasp::plot ALIAS visgrasp_plot)
set_target_properties(visgrasp_plot PROPERTIES AUTOMOC ON LINKER_LANGUAGE CXX)
target_include_directories(visgrasp_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(visgrasp_plot PUBLIC visgrasp::algo Qt6::Widgets Qt6::Charts
                      PRIVATE visgrasp::warnings)

# The operator window (visgrasp) and its library.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/CMakeLists.txt AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/main.cpp)
  add_subdirectory(app)
endif()
