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
add_link_options(-fsanitize=fuzzer,address,undefined)

set(src ${root}/src)
file(GLOB core_srcs ${src}/core/*.cpp)
add_library(jzf_core STATIC ${core_srcs})
target_include_directories(jzf_core PUBLIC ${src})
target_link_libraries(jzf_core PUBLIC glm::glm Eigen3::Eigen)
target_compile_definitions(jzf_core PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL)

add_library(jzf_mesh STATIC ${src}/surface/mesh.cpp ${src}/surface/input_mesh.cpp
            ${src}/surface/mesh_defects.cpp ${src}/io/obj_reader.cpp ${src}/io/mesh_io.cpp
            ${src}/io/atomic_file.cpp)
target_link_libraries(jzf_mesh PUBLIC jzf_core jz_openmesh)

file(GLOB pattern_srcs ${src}/pattern/*.cpp ${src}/geom2/*.cpp)
add_library(jzf_pattern STATIC ${pattern_srcs})
target_link_libraries(jzf_pattern PUBLIC jzf_core CGAL::CGAL)

foreach(fmt obj off ply stl)
  add_executable(fuzz_mesh_${fmt} fuzz_mesh.cpp)
  target_compile_definitions(fuzz_mesh_${fmt} PRIVATE JZ_FUZZ_EXT=".${fmt}")
  target_link_libraries(fuzz_mesh_${fmt} PRIVATE jzf_mesh)
endforeach()

add_executable(fuzz_scene_json fuzz_scene_json.cpp ${src}/io/scene_json.cpp ${src}/io/look_json.cpp)
target_link_libraries(fuzz_scene_json PRIVATE jzf_mesh jzf_pattern nlohmann_json::nlohmann_json)

add_executable(fuzz_pattern fuzz_pattern.cpp)
target_link_libraries(fuzz_pattern PRIVATE jzf_pattern)

# The SVG grammars (pattern/svg_path.cpp) and whole documents through io/svg_reader.cpp.
find_package(tinyxml2 REQUIRED)
add_executable(fuzz_svg_path fuzz_svg_path.cpp)
target_link_libraries(fuzz_svg_path PRIVATE jzf_pattern)
add_executable(fuzz_svg fuzz_svg.cpp ${src}/io/svg_reader.cpp)
target_link_libraries(fuzz_svg PRIVATE jzf_pattern tinyxml2::tinyxml2)

# Placement + cut through scene::Engine on small meshes from tests/data.
file(GLOB cut_srcs ${src}/surface/*.cpp ${src}/param/*.cpp ${src}/trim/*.cpp ${src}/scene/*.cpp)
list(REMOVE_ITEM cut_srcs ${src}/surface/mesh.cpp ${src}/surface/input_mesh.cpp ${src}/surface/mesh_defects.cpp)
add_library(jzf_cut STATIC ${cut_srcs})
target_link_libraries(jzf_cut PUBLIC jzf_mesh jzf_pattern)
add_executable(fuzz_place_cut fuzz_place_cut.cpp)
target_compile_definitions(fuzz_place_cut PRIVATE JZ_TEST_DATA="${root}/tests/data")
target_link_libraries(fuzz_place_cut PRIVATE jzf_cut)
