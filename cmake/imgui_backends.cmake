# Dear ImGui's backends, from Debian's libimgui-dev: the package installs their headers in
# /usr/include/imgui/backends and their sources with its examples. libimgui.a has them built
# against its own gl3w loader, which cannot start in an OSMesa context (DESIGN.md), so a target
# compiles the backend sources it needs itself. Every build that needs a backend (the lab's
# renderer, render/CMakeLists.txt; the browser build) finds it here. They are host files, also
# when cross-compiling (NO_CMAKE_FIND_ROOT_PATH).
include_guard(GLOBAL)

find_path(CRAWLERLAB_IMGUI_BACKENDS_INCLUDE_DIR imgui_impl_opengl3.h
  PATHS /usr/include/imgui/backends NO_CMAKE_FIND_ROOT_PATH
  DOC "Dear ImGui's backend headers (Debian's libimgui-dev)")
find_path(CRAWLERLAB_IMGUI_BACKENDS_SOURCE_DIR imgui_impl_opengl3.cpp
  PATHS /usr/share/doc/libimgui-dev/examples/backends NO_CMAKE_FIND_ROOT_PATH
  DOC "Dear ImGui's backend sources (Debian's libimgui-dev, with its examples)")

# crawlerlab_imgui_backend_sources(VAR backend...): VAR gets the source files of the named
# backends (opengl3: imgui_impl_opengl3.cpp); configuring fails, naming the package, where one
# is missing.
function(crawlerlab_imgui_backend_sources var)
  set(sources)
  foreach(backend ${ARGN})
    set(file imgui_impl_${backend}.cpp)
    if(NOT CRAWLERLAB_IMGUI_BACKENDS_INCLUDE_DIR OR NOT EXISTS ${CRAWLERLAB_IMGUI_BACKENDS_SOURCE_DIR}/${file})
      message(FATAL_ERROR "Dear ImGui's ${backend} backend not found (${file} and imgui_impl_${backend}.h): "
              "install Debian's libimgui-dev (scripts/install-deps.sh), which puts the sources in "
              "/usr/share/doc/libimgui-dev/examples/backends (a system that drops /usr/share/doc at "
              "install, a dpkg path-exclude, must keep that folder), or set "
              "CRAWLERLAB_IMGUI_BACKENDS_SOURCE_DIR and CRAWLERLAB_IMGUI_BACKENDS_INCLUDE_DIR.")
    endif()
    list(APPEND sources ${CRAWLERLAB_IMGUI_BACKENDS_SOURCE_DIR}/${file})
  endforeach()
  set(${var} ${sources} PARENT_SCOPE)
endfunction()
