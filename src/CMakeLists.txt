# One static library per module (docs/architecture.md). Sources are globbed per folder so a
# new algorithm is a new file pair, not a CMake edit; the dependency lines below are the
# module map and are the thing to review.
function(jz_module name)
  cmake_parse_arguments(ARG "" "" "DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(NOT srcs)  # a header-only module (or one not started yet)
    add_library(jz_${name} INTERFACE)
    target_include_directories(jz_${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(jz_${name} INTERFACE ${ARG_DEPS} ${ARG_PRIVATE_DEPS})
    return()
  endif()
  add_library(jz_${name} STATIC ${srcs})
  target_include_directories(jz_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(jz_${name} PRIVATE ${JZ_WARNINGS})
  target_link_libraries(jz_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  # Position-independent so that the Python module (src/python, a shared object) can link the
  # same libraries the command line does; CGAL's thread-local statics need it. The sanitized
  # tree builds no module.
  if(NOT JZ_SANITIZE)
    set_target_properties(jz_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endif()
endfunction()

find_package(Threads REQUIRED)  # core/deep_stack
jz_module(core DEPS glm::glm Eigen3::Eigen Threads::Threads)
target_compile_definitions(jz_core PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_XYZW_ONLY
                                          GLM_ENABLE_EXPERIMENTAL)
# view: how the model is seen and drawn (the camera, a ray's hit, the look), plain data below
# gpu and surface, which share it without seeing each other.
jz_module(view DEPS jz_core)
jz_module(geom2 DEPS jz_core PRIVATE_DEPS CGAL::CGAL)
jz_module(pattern DEPS jz_core jz_geom2)
# CGAL for surface/mesh_repair.cpp only (PMP repair); no other file of surface includes it.
jz_module(surface DEPS jz_core jz_view jz_openmesh PRIVATE_DEPS CGAL::CGAL)
jz_module(param DEPS jz_core jz_geom2 jz_surface PRIVATE_DEPS jz_cholmod)
jz_module(trim DEPS jz_core jz_geom2 jz_pattern jz_surface jz_param PRIVATE_DEPS CGAL::CGAL)
jz_module(scene DEPS jz_core jz_view jz_pattern jz_surface jz_param jz_trim)
# animate: evaluates the document's tracks over time: the animated document at time t as a
# still document (keyframe interpolation, anchors moving over the base mesh). The track types
# are document data in scene/scene.h; nothing in scene uses animate.
jz_module(animate DEPS jz_core jz_pattern jz_surface jz_scene)
jz_module(io DEPS jz_core jz_surface jz_pattern jz_scene nlohmann_json::nlohmann_json
          PRIVATE_DEPS PkgConfig::stb tinyxml2::tinyxml2 TinyGLTF::TinyGLTF ZLIB::ZLIB)
jz_module(gpu DEPS jz_core jz_view Vulkan::Vulkan)
jz_module(render DEPS jz_gpu jz_scene jz_surface)
# Scene application, the same for every front end that cuts a document (cli, python): pixel
# anchors and strokes resolved through render's GPU readback, the compute path chosen, then
# the document cut by scene's engine.
jz_module(apply DEPS jz_render jz_scene)
# What a cut produces, as every front end writes and draws it: the cut mesh file by extension
# (with the paper shell) and a mesh drawn in a look.
jz_module(output DEPS jz_render jz_io)
# The interactive viewer: the only module with GLFW and Dear ImGui (Debian's libimgui.a holds
# the GLFW and Vulkan backends).
jz_module(app DEPS jz_output jz_render jz_scene jz_io jz_animate PRIVATE_DEPS PkgConfig::imgui glfw)

file(GLOB gpu_shaders CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/shaders/*.vert
     ${CMAKE_SOURCE_DIR}/shaders/*.frag ${CMAKE_SOURCE_DIR}/compute/*.comp)
jz_add_shaders(TARGET jz_gpu SOURCES ${gpu_shaders})

# The headless commands of build/jianzhi (all but `view`).
jz_module(cli DEPS jz_apply jz_output jz_render jz_io jz_scene jz_animate CLI11::CLI11)
target_compile_definitions(jz_cli PRIVATE JZ_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The top layer: build/jianzhi's main, its command table and `view`. The only code that may
# use both cli and app; nothing uses it.
file(GLOB main_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/main/*.cpp)
add_executable(jianzhi ${main_srcs})
target_compile_options(jianzhi PRIVATE ${JZ_WARNINGS})
target_link_libraries(jianzhi PRIVATE jz_cli jz_app)
set_target_properties(jianzhi PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_compile_definitions(jianzhi PRIVATE JZ_SOURCE_DIR="${CMAKE_SOURCE_DIR}" JZ_VERSION="${PROJECT_VERSION}")

# The Python module `jianzhi` (pybind11) and the Blender add-on zip built on it: build/python/,
# build/jianzhi_blender.zip. Skipped, with a message, where pybind11 or Python's headers are missing.
add_subdirectory(python)
