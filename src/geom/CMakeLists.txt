# offtrack::geom — numbers only: no Cairo, no file I/O.
file(GLOB OFFTRACK_GEOM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(offtrack_geom STATIC ${OFFTRACK_GEOM_SOURCES})
add_library(offtrack::geom ALIAS offtrack_geom)
target_include_directories(offtrack_geom PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_link_libraries(offtrack_geom PUBLIC Eigen3::Eigen Boost::headers PkgConfig::POLYCLIPPING
                                    PRIVATE fmt::fmt offtrack_warnings)
