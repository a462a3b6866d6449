# web: the lab in a browser. The same modules as the native build (io, engine, learning, store,
# the portable render and lab sources) compiled to WebAssembly by Debian's emscripten, with
# WebGL2 for GL, and a thin platform layer of its own: the canvas and its GLFW (emscripten's),
# the main loop, the page's status, downloads and the file picker (web/main.cpp, web/page.js).
# Configured by scripts/build-web.sh (emcmake), which fetches the two source trees Debian's
# packages do not install: Dear ImGui's core (source package imgui, the version of libimgui-dev)
# and zlib (source package zlib), the CRC-32 of the store's checkpoints.

set(CRAWLERLAB_IMGUI_SOURCE_DIR "" CACHE PATH "Dear ImGui's source tree (apt-get source imgui)")
set(CRAWLERLAB_ZLIB_SOURCE_DIR "" CACHE PATH "zlib's source tree (apt-get source zlib)")
foreach(file ${CRAWLERLAB_IMGUI_SOURCE_DIR}/imgui.cpp ${CRAWLERLAB_ZLIB_SOURCE_DIR}/crc32.c)
  if(NOT EXISTS ${file})
    message(FATAL_ERROR "${file} not found: run scripts/build-web.sh, which fetches the sources "
            "(or set CRAWLERLAB_IMGUI_SOURCE_DIR and CRAWLERLAB_ZLIB_SOURCE_DIR)")
  endif()
endforeach()

# Header-only host packages (Debian's), seen through a folder of their own: adding /usr/include
# itself would put the host's C library before emscripten's.
set(host_include ${CMAKE_BINARY_DIR}/host-include)
file(MAKE_DIRECTORY ${host_include})
foreach(dir nlohmann toml++ CLI stb)
  if(NOT EXISTS /usr/include/${dir})
    message(FATAL_ERROR "/usr/include/${dir} not found: install the packages of scripts/install-deps.sh")
  endif()
  if(NOT EXISTS ${host_include}/${dir})
    file(CREATE_LINK /usr/include/${dir} ${host_include}/${dir} SYMBOLIC)
  endif()
endforeach()
set(imgui_headers /usr/include/imgui)
# The core sources must be the headers' release (libimgui-dev's, which the native lab uses).
file(STRINGS ${imgui_headers}/imgui.h native_version REGEX "^#define IMGUI_VERSION ")
file(STRINGS ${CRAWLERLAB_IMGUI_SOURCE_DIR}/imgui.h source_version REGEX "^#define IMGUI_VERSION ")
if(NOT native_version STREQUAL source_version)
  message(FATAL_ERROR "Dear ImGui: the sources in ${CRAWLERLAB_IMGUI_SOURCE_DIR} are ${source_version}, "
          "libimgui-dev's headers ${native_version}")
endif()

add_library(Eigen3::Eigen INTERFACE IMPORTED)
target_include_directories(Eigen3::Eigen SYSTEM INTERFACE /usr/include/eigen3)
foreach(target nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus CLI11::CLI11)
  add_library(${target} INTERFACE IMPORTED)
  target_include_directories(${target} SYSTEM INTERFACE ${host_include})
endforeach()

# Third-party C and C++ without the project's warnings.
file(GLOB zlib_sources ${CRAWLERLAB_ZLIB_SOURCE_DIR}/*.c)
list(FILTER zlib_sources EXCLUDE REGEX "/(example|minigzip)\\.c$")
add_library(crawlerlab_zlib STATIC ${zlib_sources})
target_include_directories(crawlerlab_zlib SYSTEM PUBLIC ${CRAWLERLAB_ZLIB_SOURCE_DIR})
target_compile_options(crawlerlab_zlib PRIVATE -w)
add_library(ZLIB::ZLIB ALIAS crawlerlab_zlib)

# Dear ImGui's core as Debian builds libimgui.a (stb from libstb-dev), its OpenGL3 and GLFW
# backends (ES 3.0 on WebGL2), and the stb implementations libstb.so gives the native build.
include(${PROJECT_SOURCE_DIR}/cmake/imgui_backends.cmake)
crawlerlab_imgui_backend_sources(imgui_backend_sources opengl3 glfw)
add_library(crawlerlab_imgui STATIC
  ${CRAWLERLAB_IMGUI_SOURCE_DIR}/imgui.cpp
  ${CRAWLERLAB_IMGUI_SOURCE_DIR}/imgui_draw.cpp
  ${CRAWLERLAB_IMGUI_SOURCE_DIR}/imgui_tables.cpp
  ${CRAWLERLAB_IMGUI_SOURCE_DIR}/imgui_widgets.cpp
  ${imgui_backend_sources}
  stb.c)
target_include_directories(crawlerlab_imgui SYSTEM PUBLIC ${imgui_headers} ${imgui_headers}/backends ${host_include}
                           /usr/include/stb)
target_compile_definitions(crawlerlab_imgui PUBLIC
  IMGUI_DISABLE_STB_RECT_PACK_IMPLEMENTATION "IMGUI_STB_RECT_PACK_FILENAME=<stb/stb_rect_pack.h>"
  IMGUI_DISABLE_STB_TRUETYPE_IMPLEMENTATION "IMGUI_STB_TRUETYPE_FILENAME=<stb/stb_truetype.h>"
  IMGUI_IMPL_OPENGL_ES3)
target_compile_options(crawlerlab_imgui PRIVATE -w)

# The project's modules, as natively.
add_subdirectory(${PROJECT_SOURCE_DIR}/io ${CMAKE_BINARY_DIR}/io)
add_subdirectory(${PROJECT_SOURCE_DIR}/engine ${CMAKE_BINARY_DIR}/engine)
add_subdirectory(${PROJECT_SOURCE_DIR}/learning ${CMAKE_BINARY_DIR}/learning)
add_subdirectory(${PROJECT_SOURCE_DIR}/store ${CMAKE_BINARY_DIR}/store)

# The shaders and the font, as arrays: render/assets.h over them (natively render/assets.cpp).
set(assets ${PROJECT_SOURCE_DIR}/assets)
set(embedded ${CMAKE_CURRENT_BINARY_DIR}/embedded_assets.cpp)
add_custom_command(OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} -DOUT=${embedded}
          "-DASSETS=draw2d_vertex_shader=${assets}/shaders/draw2d.vert|draw2d_fragment_shader=${assets}/shaders/draw2d.frag|font_ttf=${assets}/fonts/DejaVuSans.ttf"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS ${assets}/shaders/draw2d.vert ${assets}/shaders/draw2d.frag ${assets}/fonts/DejaVuSans.ttf
          ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  COMMENT "Embedding the shaders and the font"
  VERBATIM)

include(${PROJECT_SOURCE_DIR}/render/sources.cmake)
include(${PROJECT_SOURCE_DIR}/ui/lab/sources.cmake)
add_executable(crawlerlab-lab
  ${CRAWLERLAB_RENDER_PORTABLE_SOURCES}
  ${CRAWLERLAB_RENDER_IMGUI_SOURCES}
  ${embedded}
  ${CRAWLERLAB_LAB_PORTABLE_SOURCES}
  ${PROJECT_SOURCE_DIR}/ui/cli.cpp
  main.cpp
  web_page.cpp
  recording_unavailable.cpp)
target_include_directories(crawlerlab-lab PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(crawlerlab-lab PRIVATE crawlerlab_store crawlerlab_imgui nlohmann_json::nlohmann_json
                      CLI11::CLI11)
set(web_link_options
  -sUSE_GLFW=3 -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2
  -sALLOW_MEMORY_GROWTH=1 -sINITIAL_MEMORY=67108864 -sTOTAL_STACK=1048576
  -sENVIRONMENT=web -sEXIT_RUNTIME=0
  "-sEXPORTED_FUNCTIONS=_main,_crawlerlab_web_open_policy"
  "-sEXPORTED_RUNTIME_METHODS=ccall,FS"
  -sFORCE_FILESYSTEM=1
  --pre-js ${CMAKE_CURRENT_SOURCE_DIR}/page.js)
target_link_options(crawlerlab-lab PRIVATE ${web_link_options})
set_property(TARGET crawlerlab-lab APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/page.js)

# The site: the page, the script, the module.
set(site ${CMAKE_BINARY_DIR}/site)
add_custom_command(TARGET crawlerlab-lab POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E make_directory ${site}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different $<TARGET_FILE_DIR:crawlerlab-lab>/crawlerlab-lab.js
          $<TARGET_FILE_DIR:crawlerlab-lab>/crawlerlab-lab.wasm ${CMAKE_CURRENT_SOURCE_DIR}/index.html ${site}
  COMMENT "The site in ${site}")
# The stand-in keeps the native class's members, which it does not use.
set_source_files_properties(recording_unavailable.cpp PROPERTIES COMPILE_OPTIONS -Wno-unused-private-field)
