# visibility_graph.cc is the only file that includes CGAL (header-only): it
# is compiled on its own so that CGAL's flags (-frounding-math, its defines)
# stay out of the other planner files.  Under the sanitizers UBSan's vptr
# check is off for it: CGAL's arrangement iterators static_cast a base face
# to its derived type (harmless, but reported as a bad downcast).
add_library(mpteb_planners_cgal OBJECT visibility_graph.cc)
set_target_properties(mpteb_planners_cgal PROPERTIES POSITION_INDEPENDENT_CODE ON)
# -Wno-maybe-uninitialized: GCC 12 flags a default-constructed Line_2 inside
# CGAL's Epic_converter (a false positive in CGAL's code, not ours).
target_compile_options(mpteb_planners_cgal PRIVATE ${MPTEB_WARNINGS}
                       -Wno-maybe-uninitialized)
if(MPTEB_SANITIZE)
  target_compile_options(mpteb_planners_cgal PRIVATE -fno-sanitize=vptr)
endif()
target_include_directories(mpteb_planners_cgal PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(mpteb_planners_cgal PRIVATE
  CGAL::CGAL Eigen3::Eigen glog::glog)

mpteb_add_library(planners
  SOURCES
    band_checks.cc
    crowd_agent_config.cc
    crowd_agent_planner.cc
    dwa_config.cc
    dwa_planner.cc
    evasion.cc
    give_way.cc
    h_signature.cc
    homotopy_planner.cc
    initial_path.cc
    meeting_point.cc
    mpteb_config.cc
    mpteb_planner.cc
    planner.cc
    planner_factory.cc
    scene.cc
    stop_reason.cc
    task_arena_pool.cc
    teb_band_optimizer.cc
    teb_config.cc
    teb_planner.cc
    timed_elastic_band.cc
    $<TARGET_OBJECTS:mpteb_planners_cgal>
  HEADERS
    band_checks.h
    crowd_agent_config.h
    crowd_agent_planner.h
    dwa_config.h
    dwa_planner.h
    evasion.h
    give_way.h
    h_signature.h
    homotopy_planner.h
    initial_path.h
    meeting_point.h
    mpteb_config.h
    mpteb_planner.h
    planner.h
    planner_factory.h
    scene.h
    stop_reason.h
    task_arena_pool.h
    teb_band_optimizer.h
    teb_config.h
    teb_planner.h
    timed_elastic_band.h
    visibility_graph.h
  PUBLIC_DEPS
    mpteb::terms
    mpteb::edges
    mpteb::vertices
    mpteb::agents
    mpteb::framework
  # hteb: TBB runs the bands in parallel; the GMP/MPFR libraries are those
  # of CGAL's number types (visibility_graph.cc, above), linked by name so
  # that the installed package needs no CGAL config.
  PRIVATE_DEPS
    TBB::tbb
    gmpxx gmp mpfr
)
