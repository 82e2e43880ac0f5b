# Google Benchmark executables, one per bench/bench_*.cpp; run with `tools/jz bench`.
find_package(benchmark REQUIRED)
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
list(FILTER bench_srcs EXCLUDE REGEX "bench_(meshes|scenes)\\.cpp$")  # shared helpers, not benchmarks
foreach(src ${bench_srcs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} ${CMAKE_CURRENT_SOURCE_DIR}/bench_meshes.cpp ${CMAKE_CURRENT_SOURCE_DIR}/bench_scenes.cpp)
  target_compile_options(${name} PRIVATE ${JZ_WARNINGS})
  target_link_libraries(${name} PRIVATE jz_render jz_io jz_scene jz_animate benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE
    JZ_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data"
    JZ_SHARED_MESHES="${CMAKE_SOURCE_DIR}/../shared/meshes")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endforeach()
# The LSCM benchmark measures CGAL's LSCM_parameterizer_3 as its baseline, in the same run.
if(TARGET bench_lscm)
  target_link_libraries(bench_lscm PRIVATE CGAL::CGAL)
endif()
# The viewer benchmark drives `jianzhi view` under xvfb-run and times its edits in-process.
if(TARGET bench_viewer)
  target_link_libraries(bench_viewer PRIVATE jz_app)
  target_compile_definitions(bench_viewer PRIVATE JZ_BINARY="$<TARGET_FILE:jianzhi>")
  add_dependencies(bench_viewer jianzhi)
endif()
# The animate benchmark also runs `jianzhi animate` itself on the blooming example.
if(TARGET bench_animate)
  target_compile_definitions(bench_animate PRIVATE JZ_BINARY="$<TARGET_FILE:jianzhi>")
  add_dependencies(bench_animate jianzhi)
endif()
# The pattern benchmark folds even-odd loops with CGAL's Boolean operations as a baseline.
if(TARGET bench_pattern)
  target_link_libraries(bench_pattern PRIVATE CGAL::CGAL)
endif()
# The CDT benchmark builds CGAL's other triangulations of the same inputs beside geom2's.
if(TARGET bench_cdt)
  target_link_libraries(bench_cdt PRIVATE CGAL::CGAL)
endif()
# The engine benchmark measures CGAL's corefinement (PMP) as the global baseline, and
# Manifold through tools/manifold_difference.mjs (npm's manifold-3d in .gl/node).
if(TARGET bench_engine)
  target_link_libraries(bench_engine PRIVATE CGAL::CGAL)
  target_compile_definitions(bench_engine PRIVATE JZ_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()
