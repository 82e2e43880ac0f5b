cmake_minimum_required(VERSION 3.25)
project(jianzhi LANGUAGES C CXX VERSION 0.1.0)

# Release by default: benchmarks and the demo are meant to be fast; tests run the same build.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/third_party)

# Every dependency comes from Debian packages; nothing is downloaded.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(glm REQUIRED)
find_package(OpenMesh REQUIRED)
find_package(CGAL REQUIRED)
find_package(Vulkan REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(TBB REQUIRED)
find_package(tinyxml2 REQUIRED)  # SVG designs (io/svg_reader)
find_package(TinyGLTF REQUIRED)  # glTF export (io/gltf_writer.cpp only)
find_package(glfw3 REQUIRED)
find_package(ZLIB REQUIRED)  # fast PNG frames for animation (io/png.cpp)
find_package(PkgConfig REQUIRED)
pkg_check_modules(imgui REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(stb REQUIRED IMPORTED_TARGET stb)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
include(third_party/openmesh.cmake)
include(third_party/shaders.cmake)
include(third_party/cholmod.cmake)

# Warnings on for our code only (dependencies come in as SYSTEM includes).
set(JZ_WARNINGS -Wall -Wextra -Wpedantic -Wno-missing-field-initializers)

# tools/jz test --sanitize and tools/jz fuzz: one clang tree (build-san/) with ASan + UBSan for
# the libraries, the tests and the libFuzzer targets; the libraries also carry libFuzzer's
# coverage there. The benchmarks are left out of it.
option(JZ_SANITIZE "Build with ASan + UBSan (clang), with the fuzz targets in fuzz/" OFF)
if(JZ_SANITIZE)
  include(tools/sanitize/sanitize.cmake)
endif()

enable_testing()
if(JZ_SANITIZE)
  set_property(DIRECTORY APPEND PROPERTY COMPILE_OPTIONS ${JZ_COVERAGE_FLAGS})
  add_subdirectory(src)
  # No comparison tracing in the numeric libraries: there it hooks every loop bound and index
  # test (28% of fuzz_place_cut's time), none of them a value read from the input; the
  # parsers and pattern parameters (io, pattern) keep it.
  foreach(lib jz_geom2 jz_param jz_surface jz_trim jz_scene)
    target_compile_options(${lib} PRIVATE -fno-sanitize-coverage=trace-cmp)
  endforeach()
  get_property(opts DIRECTORY PROPERTY COMPILE_OPTIONS)
  list(REMOVE_ITEM opts ${JZ_COVERAGE_FLAGS})
  set_property(DIRECTORY PROPERTY COMPILE_OPTIONS ${opts})
  add_subdirectory(tests)
  add_subdirectory(fuzz)
else()
  add_subdirectory(src)
  add_subdirectory(tests)
  add_subdirectory(bench)
endif()
