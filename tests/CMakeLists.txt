# One GoogleTest executable per tests/test_*.cpp. Files named test_gpu_* (Vulkan on
# lavapipe) get the label "gpu"; the rest get "cpu". The test meshes live in tests/data so a
# plain clone is enough.
find_package(GTest REQUIRED)
include(GoogleTest)
# Paths to the committed data and the mesh-asset catalog (support/mesh_assets.h), built once.
add_library(jz_test_support STATIC support/test_support.cpp support/mesh_assets.cpp)
target_include_directories(jz_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_options(jz_test_support PRIVATE ${JZ_WARNINGS})
target_link_libraries(jz_test_support PUBLIC jz_io)
target_compile_definitions(jz_test_support PRIVATE
  JZ_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data" JZ_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
file(GLOB test_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${test_srcs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE ${JZ_WARNINGS})
  target_link_libraries(${name} PRIVATE jz_test_support jz_render jz_io jz_scene jz_animate GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    JZ_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    JZ_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    JZ_BINARY="$<TARGET_FILE:jianzhi>")
  add_dependencies(${name} jianzhi)
  if(name STREQUAL "test_gltf_export")  # reads the files back with tinygltf
    target_link_libraries(${name} PRIVATE TinyGLTF::TinyGLTF)
  endif()
  if(name MATCHES "^test_gpu_viewer|^test_viewer")  # the viewer's parts, and xvfb-run around the binary
    target_link_libraries(${name} PRIVATE jz_app)
  endif()
  if(name STREQUAL "test_viewer_panels")  # draws the panels with Dear ImGui, no window
    target_link_libraries(${name} PRIVATE PkgConfig::imgui)
  endif()
  if(name STREQUAL "test_gpu_viewer_targets")  # opens its GLFW window in-process: its own X server
    set_target_properties(${name} PROPERTIES CROSSCOMPILING_EMULATOR "xvfb-run;-a")
  endif()
  if(name MATCHES "^test_gpu_")
    set(label gpu)
  else()
    set(label cpu)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60
                       WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
endforeach()

# The Python module (pytest with Debian's python3-pytest, label python) and the Blender add-on
# (blender -b, label blender); each skips with a message where pytest or blender is missing.
if(TARGET jianzhi_python)
  add_test(NAME python_module COMMAND ${JZ_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/run_pytest.py)
  set_tests_properties(python_module PROPERTIES LABELS python SKIP_RETURN_CODE 77 TIMEOUT 600
    ENVIRONMENT "JZ_PYTHON_DIR=${JZ_PYTHON_DIR};JZ_BINARY=$<TARGET_FILE:jianzhi>;JZ_SOURCE_DIR=${CMAKE_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
  add_test(NAME blender_addon COMMAND ${JZ_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/blender/run_blender.py
           ${CMAKE_CURRENT_SOURCE_DIR}/blender/test_addon.py ${JZ_BLENDER_ZIP} $<TARGET_FILE:jianzhi>)
  set_tests_properties(blender_addon PROPERTIES LABELS blender SKIP_RETURN_CODE 77 TIMEOUT 900
    ENVIRONMENT "JZ_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
  add_test(NAME blender_tool COMMAND ${JZ_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/blender/run_blender.py
           ${CMAKE_CURRENT_SOURCE_DIR}/blender/test_tool.py ${JZ_BLENDER_ZIP} $<TARGET_FILE:jianzhi>)
  set_tests_properties(blender_tool PROPERTIES LABELS blender SKIP_RETURN_CODE 77 TIMEOUT 600
    ENVIRONMENT "JZ_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
endif()
