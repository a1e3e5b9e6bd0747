# The operator and tuning window: library visgrasp_app (everything but main.cpp, so the tests
# link the window without its main) and the executable visgrasp.
file(GLOB VISGRASP_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM VISGRASP_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(visgrasp_app STATIC ${VISGRASP_APP_SOURCES})
add_library(visgrasp::app ALIAS visgrasp_app)
set_target_properties(visgrasp_app PROPERTIES AUTOMOC ON LINKER_LANGUAGE CXX)
target_compile_features(visgrasp_app PUBLIC cxx_std_20)
target_include_directories(visgrasp_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(visgrasp_app PUBLIC visgrasp::plot visgrasp::runtime Qt6::Widgets
                      Qt6::SerialPort PRIVATE visgrasp::warnings)
# VISGRASP_HAVE_APP: tests/gui/window*_test.cpp compile to nothing in a test binary without it.
target_compile_definitions(visgrasp_app PUBLIC VISGRASP_HAVE_APP
  VISGRASP_TRANSLATIONS_DIR="${PROJECT_SOURCE_DIR}/translations")

# Translations: the .qm files are embedded in the library under :/i18n. lupdate scans the
# window's sources, the plot library's (titles and legends), the engine runtime's (its
# messages and events reach the window's log and dialogs) and the arbiter's event formats and
# behaviour names (marked with QT_TRANSLATE_NOOP; the runtime translates them, eventText).
file(GLOB VISGRASP_PLOT_TR_SOURCES ${PROJECT_SOURCE_DIR}/gui/plot/*.cpp
     ${PROJECT_SOURCE_DIR}/engine/runtime/*.cpp ${PROJECT_SOURCE_DIR}/engine/runtime/*.h)
qt_add_translations(visgrasp_app
  TS_FILES ${PROJECT_SOURCE_DIR}/translations/visgrasp_zh_TW.ts
  SOURCES ${VISGRASP_APP_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp
          ${VISGRASP_PLOT_TR_SOURCES} ${PROJECT_SOURCE_DIR}/engine/robot/serial_link.cpp
          ${PROJECT_SOURCE_DIR}/engine/behavior/arbiter.cpp
          ${PROJECT_SOURCE_DIR}/engine/behavior/tick_record.cpp
          ${PROJECT_SOURCE_DIR}/engine/control/control_law.cpp
  RESOURCE_PREFIX /i18n
  LUPDATE_OPTIONS -no-obsolete -locations none)

add_executable(visgrasp main.cpp)
target_link_libraries(visgrasp PRIVATE visgrasp::app visgrasp::warnings)
