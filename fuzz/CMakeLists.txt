# libFuzzer targets, part of the sanitized tree only (JZ_SANITIZE with clang: tools/jz fuzz and
# tools/jz test --sanitize share build-san/). They link the project's own libraries, which in
# that tree carry ASan, UBSan and libFuzzer's coverage (tools/sanitize/sanitize.cmake), so one
# sanitized build serves the fuzz targets and the whole test suite.
function(jz_fuzz_target name)
  add_executable(${name} ${ARGN})
  target_compile_options(${name} PRIVATE ${JZ_WARNINGS} -fsanitize=fuzzer-no-link)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE JZ_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data")
endfunction()

foreach(fmt obj off ply stl)
  jz_fuzz_target(fuzz_mesh_${fmt} fuzz_mesh.cpp)
  target_compile_definitions(fuzz_mesh_${fmt} PRIVATE JZ_FUZZ_EXT=".${fmt}")
  target_link_libraries(fuzz_mesh_${fmt} PRIVATE jz_io)
endforeach()

jz_fuzz_target(fuzz_scene_json fuzz_scene_json.cpp)
target_link_libraries(fuzz_scene_json PRIVATE jz_io jz_animate)

jz_fuzz_target(fuzz_pattern fuzz_pattern.cpp)
target_link_libraries(fuzz_pattern PRIVATE jz_pattern)

# The SVG grammars (pattern/svg_path.cpp) and whole documents through io/svg_reader.cpp.
jz_fuzz_target(fuzz_svg_path fuzz_svg_path.cpp)
target_link_libraries(fuzz_svg_path PRIVATE jz_pattern)
jz_fuzz_target(fuzz_svg fuzz_svg.cpp)
target_link_libraries(fuzz_svg PRIVATE jz_io)

# Placement + cut through scene::Engine on small meshes from tests/data.
jz_fuzz_target(fuzz_place_cut fuzz_place_cut.cpp)
target_link_libraries(fuzz_place_cut PRIVATE jz_scene jz_io)

add_custom_target(fuzz_targets DEPENDS fuzz_mesh_obj fuzz_mesh_off fuzz_mesh_ply fuzz_mesh_stl fuzz_scene_json
                  fuzz_pattern fuzz_svg_path fuzz_svg fuzz_place_cut)
