# offtrack::geom — numbers only: no Cairo, no file I/O.
set(OFFTRACK_GEOM_SOURCES
    adaptive.cpp
    bicycle_constraints.cpp
    bicycle_grid.cpp
    bicycle_params.cpp
    bicycle_pitch.cpp
    bicycle_quartic.cpp
    bresse.cpp
    clearance.cpp
    convex_overlap.cpp
    corner.cpp
    design_turn.cpp
    envelope.cpp
    euler_savary.cpp
    euler_savary_point.cpp
    event_wording.cpp
    events.cpp
    exact_tractrix.cpp
    fresnel.cpp
    kinematics.cpp
    metrics.cpp
    path.cpp
    piecewise_model.cpp
    plan_path.cpp
    polygon_query.cpp
    rear_guide.cpp
    sayers.cpp
    solve.cpp
    steady.cpp
    swept.cpp
    swept_samples.cpp
    tracks.cpp
    tractrix_curves.cpp
    trajectory.cpp
    turn_radii.cpp
    unit_bresse.cpp
    vehicle.cpp
    work.cpp)
offtrack_check_sources(${CMAKE_CURRENT_SOURCE_DIR} ${OFFTRACK_GEOM_SOURCES})
add_library(offtrack_geom STATIC ${OFFTRACK_GEOM_SOURCES})
offtrack_unity_build(offtrack_geom)
add_library(offtrack::geom ALIAS offtrack_geom)
set_target_properties(offtrack_geom PROPERTIES EXPORT_NAME geom OUTPUT_NAME offtrack_geom)
target_include_directories(offtrack_geom PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/offtrack>)
# Eigen appears in the public headers (Vec2); Boost (odeint, math) and Clipper only in .cpp files.
target_link_libraries(offtrack_geom PUBLIC Eigen3::Eigen
                                    PRIVATE Boost::headers PkgConfig::POLYCLIPPING fmt::fmt
                                            $<BUILD_INTERFACE:offtrack_warnings>)
offtrack_install_headers(geom)
