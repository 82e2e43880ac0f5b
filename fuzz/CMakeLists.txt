# libFuzzer targets (clang only): configured apart from the main build by `tools/jz fuzz`
# into build-fuzz/, every file compiled with -fsanitize=fuzzer-no-link,address,undefined.
# Each target lists the sources it needs, so neither Vulkan nor the cutter is built here.
cmake_minimum_required(VERSION 3.25)
project(jianzhi_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "fuzz/ needs clang (libFuzzer): configure with CXX=clang++-14")
endif()
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()
set(root ${CMAKE_CURRENT_SOURCE_DIR}/..)
list(APPEND CMAKE_MODULE_PATH ${root}/third_party)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(glm REQUIRED)
find_package(OpenMesh REQUIRED)
find_package(CGAL REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
include(${root}/third_party/openmesh.cmake)

# vptr is off: CGAL's arrangement iterators (2D booleans) downcast list nodes in a way UBSan's
# vptr check reports (CGAL/Arrangement_2/Arrangement_2_iterators.h:293); not ours to fix.
add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize=vptr
                    -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1)
# Fuzz targets link libFuzzer (its main); the sanitized unit tests below link gtest's.
function(jz_fuzz_target name)
  add_executable(${name} ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endfunction()

set(src ${root}/src)
file(GLOB core_srcs CONFIGURE_DEPENDS ${src}/core/*.cpp)
add_library(jzf_core STATIC ${core_srcs})
target_include_directories(jzf_core PUBLIC ${src})
target_link_libraries(jzf_core PUBLIC glm::glm Eigen3::Eigen)
target_compile_definitions(jzf_core PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL)

add_library(jzf_mesh STATIC ${src}/surface/mesh.cpp ${src}/surface/input_mesh.cpp
            ${src}/surface/mesh_defects.cpp ${src}/io/obj_reader.cpp ${src}/io/openmesh_precheck.cpp ${src}/io/mesh_io.cpp
            ${src}/io/atomic_file.cpp)
target_link_libraries(jzf_mesh PUBLIC jzf_core jz_openmesh)

file(GLOB pattern_srcs CONFIGURE_DEPENDS ${src}/pattern/*.cpp ${src}/geom2/*.cpp)
add_library(jzf_pattern STATIC ${pattern_srcs})
target_link_libraries(jzf_pattern PUBLIC jzf_core CGAL::CGAL)

foreach(fmt obj off ply stl)
  jz_fuzz_target(fuzz_mesh_${fmt} fuzz_mesh.cpp)
  target_compile_definitions(fuzz_mesh_${fmt} PRIVATE JZ_FUZZ_EXT=".${fmt}")
  target_link_libraries(fuzz_mesh_${fmt} PRIVATE jzf_mesh)
endforeach()

jz_fuzz_target(fuzz_scene_json fuzz_scene_json.cpp)
add_library(jzf_scene_json STATIC ${src}/io/scene_json.cpp ${src}/io/look_json.cpp ${src}/io/animation_json.cpp)
target_link_libraries(jzf_scene_json PUBLIC jzf_mesh jzf_pattern jzf_svg_reader nlohmann_json::nlohmann_json)
target_link_libraries(fuzz_scene_json PRIVATE jzf_scene_json)

jz_fuzz_target(fuzz_pattern fuzz_pattern.cpp)
target_link_libraries(fuzz_pattern PRIVATE jzf_pattern)

# The SVG grammars (pattern/svg_path.cpp) and whole documents through io/svg_reader.cpp.
find_package(tinyxml2 REQUIRED)
jz_fuzz_target(fuzz_svg_path fuzz_svg_path.cpp)
target_link_libraries(fuzz_svg_path PRIVATE jzf_pattern)
add_library(jzf_svg_reader STATIC ${src}/io/svg_reader.cpp)
target_link_libraries(jzf_svg_reader PUBLIC jzf_pattern tinyxml2::tinyxml2)
jz_fuzz_target(fuzz_svg fuzz_svg.cpp)
target_link_libraries(fuzz_svg PRIVATE jzf_svg_reader)

# Placement + cut through scene::Engine on small meshes from tests/data.
file(GLOB cut_srcs CONFIGURE_DEPENDS ${src}/surface/*.cpp ${src}/param/*.cpp ${src}/trim/*.cpp ${src}/scene/*.cpp)
list(REMOVE_ITEM cut_srcs ${src}/surface/mesh.cpp ${src}/surface/input_mesh.cpp ${src}/surface/mesh_defects.cpp)
add_library(jzf_cut STATIC ${cut_srcs})
target_link_libraries(jzf_cut PUBLIC jzf_mesh jzf_pattern)
jz_fuzz_target(fuzz_place_cut fuzz_place_cut.cpp)
target_compile_definitions(fuzz_place_cut PRIVATE JZ_TEST_DATA="${root}/tests/data")
target_link_libraries(fuzz_place_cut PRIVATE jzf_cut)

# The unit tests of the modules built here, against these same instrumented libraries
# (ASan + UBSan, clang): `tools/jz fuzz` runs them first. A quick sanitizer pass that needs no
# second build of the project; `tools/jz test --sanitize` (gcc, build-asan/) runs everything.
find_package(GTest REQUIRED)
set(jz_sanitized_tests engine cut mesh_io topology lscm chart_fold_free region
    geom2_boolean pattern_all svg_design scene_json fuzz_regressions)
foreach(t ${jz_sanitized_tests})
  if(NOT EXISTS ${root}/tests/test_${t}.cpp)
    continue()
  endif()
  add_executable(stest_${t} ${root}/tests/test_${t}.cpp ${root}/tests/support/test_support.cpp)
  target_include_directories(stest_${t} PRIVATE ${root}/tests/support)
  target_link_options(stest_${t} PRIVATE -fsanitize=address,undefined)
  target_link_libraries(stest_${t} PRIVATE jzf_cut jzf_svg_reader jzf_scene_json GTest::gtest_main)
  target_compile_definitions(stest_${t} PRIVATE JZ_TEST_DATA="${root}/tests/data"
                             JZ_SOURCE_DIR="${root}" JZ_BINARY="")
endforeach()
