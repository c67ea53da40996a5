# offtrack::render — backend-neutral Scene and its backends (Cairo: PDF/SVG/PNG; dxflib: DXF).
if(NOT TARGET PkgConfig::DXFLIB)
  message(FATAL_ERROR "dxflib not found (pkg-config dxflib): install libdxflib-dev")
endif()
file(GLOB OFFTRACK_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(OFFTRACK_RENDER_SOURCES)
  add_library(offtrack_render STATIC ${OFFTRACK_RENDER_SOURCES})
  add_library(offtrack::render ALIAS offtrack_render)
  target_include_directories(offtrack_render PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
  target_link_libraries(offtrack_render PUBLIC offtrack::geom offtrack::io fmt::fmt
                                        PRIVATE PkgConfig::CAIRO PkgConfig::FREETYPE PkgConfig::DXFLIB
                                                offtrack_warnings)
  target_compile_definitions(offtrack_render PRIVATE
    OFFTRACK_FONT_DIR="/usr/share/fonts/truetype/dejavu")
endif()
