# The Python module `jianzhi`: a thin pybind11 layer over the libraries the command line and the
# viewer use (scene, io, render). Built against Debian's /usr/bin/python3, the interpreter
# Debian's Blender runs, into build/python/ with its type stub. pybind11 appears only here.
if(JZ_SANITIZE)  # an instrumented module would need the sanitizer runtime loaded before Python
  return()
endif()
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.9 COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
if(Python_FOUND)
  find_package(pybind11 2.10 CONFIG QUIET)
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "jianzhi: no pybind11 or Python headers (apt-get install pybind11-dev python3-dev): "
                 "the Python module and the Blender add-on are not built")
  return()
endif()
# The tests run the interpreter the module was built for.
set(JZ_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "interpreter of the jianzhi module")

file(GLOB python_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# NO_EXTRAS: no link-time optimization of the module (it links the same static libraries as the
# command line; LTO of the glue buys nothing and costs a slow link).
pybind11_add_module(jianzhi_python MODULE NO_EXTRAS ${python_srcs})
target_compile_options(jianzhi_python PRIVATE ${JZ_WARNINGS})
target_link_libraries(jianzhi_python PRIVATE jz_apply jz_output jz_render jz_io jz_scene)
set(JZ_PYTHON_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "folder of the jianzhi module")
set_target_properties(jianzhi_python PROPERTIES OUTPUT_NAME jianzhi
                      LIBRARY_OUTPUT_DIRECTORY ${JZ_PYTHON_DIR})
target_compile_definitions(jianzhi_python PRIVATE JZ_VERSION="${PROJECT_VERSION}")
add_custom_command(TARGET jianzhi_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/jianzhi.pyi ${JZ_PYTHON_DIR}/jianzhi.pyi
  VERBATIM)

# The Blender add-on: blender/jianzhi_blender/*.py, the module above and the pattern
# thumbnails (`jianzhi gallery`'s PNG per pattern) packed as build/jianzhi_blender.zip, the
# file Blender's Preferences > Add-ons > Install takes.
file(GLOB addon_srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/blender/jianzhi_blender/*.py)
set(addon_stage ${CMAKE_BINARY_DIR}/blender)
set(addon_zip ${CMAKE_BINARY_DIR}/jianzhi_blender.zip)
add_custom_command(
  OUTPUT ${addon_zip}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${addon_stage}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${addon_stage}/jianzhi_blender/thumbnails
  COMMAND ${CMAKE_COMMAND} -E copy ${addon_srcs} ${addon_stage}/jianzhi_blender/
  COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:jianzhi_python> ${CMAKE_CURRENT_SOURCE_DIR}/jianzhi.pyi
          ${addon_stage}/jianzhi_blender/
  COMMAND ${CMAKE_COMMAND} -DJIANZHI=$<TARGET_FILE:jianzhi> -DOUT=${addon_stage}/jianzhi_blender/thumbnails
          -P ${CMAKE_CURRENT_SOURCE_DIR}/thumbnails.cmake
  COMMAND ${CMAKE_COMMAND} -E chdir ${addon_stage} ${CMAKE_COMMAND} -E tar cf ${addon_zip} --format=zip jianzhi_blender
  DEPENDS jianzhi_python jianzhi ${addon_srcs} ${CMAKE_CURRENT_SOURCE_DIR}/jianzhi.pyi
          ${CMAKE_CURRENT_SOURCE_DIR}/thumbnails.cmake
  COMMENT "Packing the Blender add-on build/jianzhi_blender.zip"
  VERBATIM)
add_custom_target(jianzhi_blender_zip ALL DEPENDS ${addon_zip})
set(JZ_BLENDER_ZIP ${addon_zip} CACHE INTERNAL "the Blender add-on zip")
