# render: the only module that calls OpenGL. An OSMesa offscreen context (core profile) through
# a glad2 loader, a 2D drawing layer, scenes (crawler, kymographs, strips) and frame sinks (PNG,
# MP4 through libav). Headless targets never link libGL (DESIGN.md): libOSMesa exports the GL
# entry points and glad loads them through OSMesaGetProcAddress.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED stb)
pkg_check_modules(IMGUI REQUIRED imgui)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET GLOBAL libavformat libavcodec libavutil)

# The glad2 GL loader, GL 3.3 core and no extensions, generated into the build folder when
# configuring, by Debian's python3-glad (glad 2.0.2) from the specifications it ships
# (--reproducible: nothing is fetched). Generated again only when the command changes or its
# output is gone, so a reconfigure rebuilds nothing. The same loader serves the OSMesa context
# (gladLoadGL with OSMesaGetProcAddress, gl_context.cpp) and a GLFW window. /usr/bin first: the
# package's generator, over another glad (pip's) earlier on PATH.
find_program(CRAWLERLAB_GLAD glad HINTS /usr/bin DOC "glad2, the GL loader generator (Debian's python3-glad)")
if(NOT CRAWLERLAB_GLAD)
  message(FATAL_ERROR "glad (the GL loader generator) not found: install Debian's python3-glad "
          "(scripts/install-deps.sh), or configure with -DCRAWLERLAB_BUILD_RENDER=OFF")
endif()
set(glad_dir ${CMAKE_CURRENT_BINARY_DIR}/glad)
set(glad_command ${CRAWLERLAB_GLAD} --api gl:core=3.3 --extensions= --out-path ${glad_dir} --reproducible --quiet c)
set(glad_made "")
if(EXISTS ${glad_dir}/command.txt)
  file(READ ${glad_dir}/command.txt glad_made)
endif()
if(NOT glad_made STREQUAL "${glad_command}" OR NOT EXISTS ${glad_dir}/src/gl.c)
  file(REMOVE_RECURSE ${glad_dir})
  execute_process(COMMAND ${glad_command} RESULT_VARIABLE glad_result OUTPUT_VARIABLE glad_log ERROR_VARIABLE glad_log)
  if(NOT glad_result EQUAL 0 OR NOT EXISTS ${glad_dir}/src/gl.c)
    message(FATAL_ERROR "glad could not generate the GL loader (${glad_result}): ${glad_command}\n${glad_log}")
  endif()
  file(WRITE ${glad_dir}/command.txt "${glad_command}")
endif()
# Generated code gets no project warnings.
add_library(crawlerlab_glad STATIC ${glad_dir}/src/gl.c)
target_include_directories(crawlerlab_glad SYSTEM PUBLIC ${glad_dir}/include)
set_source_files_properties(${glad_dir}/src/gl.c PROPERTIES COMPILE_OPTIONS "-w")

# Shaders and the font are linked into the library (.incbin), so the binary runs from anywhere.
set(CRAWLERLAB_ASSET_DIR ${PROJECT_SOURCE_DIR}/assets)
# The font's atlas at the default sizes, rasterised once here by a tool of the build
# (render/font_bake.cpp) rather than at every start of a rendering command.
set(CRAWLERLAB_FONT_ATLAS ${CMAKE_CURRENT_BINARY_DIR}/font_atlas.bin)
add_executable(crawlerlab_font_bake font_bake.cpp font_atlas.cpp)
target_include_directories(crawlerlab_font_bake PRIVATE ${PROJECT_SOURCE_DIR})
target_include_directories(crawlerlab_font_bake SYSTEM PRIVATE ${IMGUI_INCLUDE_DIRS})
target_link_directories(crawlerlab_font_bake PRIVATE ${IMGUI_LIBRARY_DIRS})
target_link_libraries(crawlerlab_font_bake PRIVATE ${IMGUI_LIBRARIES})
add_custom_command(OUTPUT ${CRAWLERLAB_FONT_ATLAS}
  COMMAND crawlerlab_font_bake ${CRAWLERLAB_ASSET_DIR}/fonts/DejaVuSans.ttf ${CRAWLERLAB_FONT_ATLAS}
  DEPENDS crawlerlab_font_bake ${CRAWLERLAB_ASSET_DIR}/fonts/DejaVuSans.ttf
  COMMENT "Baking the font's atlas"
  VERBATIM)
set(CRAWLERLAB_EMBEDDED_ASSETS
  ${CRAWLERLAB_ASSET_DIR}/shaders/draw2d.vert
  ${CRAWLERLAB_ASSET_DIR}/shaders/draw2d.frag
  ${CRAWLERLAB_ASSET_DIR}/fonts/DejaVuSans.ttf
  ${CRAWLERLAB_FONT_ATLAS})
configure_file(embedded_assets.S.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_assets.S @ONLY)
set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/embedded_assets.S PROPERTIES
  OBJECT_DEPENDS "${CRAWLERLAB_EMBEDDED_ASSETS}")

include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)
add_library(crawlerlab_render STATIC
  ${CRAWLERLAB_RENDER_PORTABLE_SOURCES}
  assets.cpp
  gl_context.cpp
  strip.cpp
  video_frame.cpp
  yuv.cpp
  video_sink.cpp
  shared_library.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_assets.S
  ${CRAWLERLAB_FONT_ATLAS}
)
enable_language(ASM)
target_include_directories(crawlerlab_render PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(crawlerlab_render SYSTEM PRIVATE ${STB_INCLUDE_DIRS} ${IMGUI_INCLUDE_DIRS})
# libimgui.a provides the font atlas (ImFontAtlas; stb_truetype from libstb); only its core objects are pulled in.
target_link_directories(crawlerlab_render PUBLIC ${IMGUI_LIBRARY_DIRS})
# OSMesa and libav are opened at run time, when a command first renders or encodes
# (shared_library.h): only their headers are needed here, and the file name of OSMesa's
# library, which its headers do not carry.
target_include_directories(crawlerlab_render SYSTEM PRIVATE ${OSMESA_INCLUDE_DIRS} ${LIBAV_INCLUDE_DIRS})
find_library(CRAWLERLAB_OSMESA_LIBRARY NAMES OSMesa HINTS ${OSMESA_LIBRARY_DIRS} REQUIRED)
get_filename_component(osmesa_real ${CRAWLERLAB_OSMESA_LIBRARY} REALPATH)
get_filename_component(osmesa_real ${osmesa_real} NAME)
string(REGEX MATCH "^libOSMesa\\.so\\.[0-9]+" osmesa_soname ${osmesa_real})
if(NOT osmesa_soname)
  set(osmesa_soname libOSMesa.so)
endif()
set_source_files_properties(gl_context.cpp PROPERTIES COMPILE_DEFINITIONS "CRAWLERLAB_OSMESA_SONAME=\"${osmesa_soname}\"")
target_link_libraries(crawlerlab_render
  PUBLIC crawlerlab_engine crawlerlab_io crawlerlab_glad Threads::Threads ${CMAKE_DL_LIBS}
  PRIVATE ${IMGUI_LIBRARIES})

# The lab's GL pieces (ui/lab): Dear ImGui's OpenGL3 backend compiled against glad (it then
# starts in OSMesa too; libimgui.a's copy cannot), ImGui textures, and a GLFW window. A separate
# library, so headless targets link neither GLFW nor the backend. GLFW opens libGL at run time
# only when a window is created.
find_package(glfw3 REQUIRED)
include(${PROJECT_SOURCE_DIR}/cmake/imgui_backends.cmake)
crawlerlab_imgui_backend_sources(imgui_backend_sources opengl3)
add_library(crawlerlab_render_lab STATIC
  ${CRAWLERLAB_RENDER_IMGUI_SOURCES}
  window_context.cpp
  ${imgui_backend_sources}
)
target_compile_definitions(crawlerlab_render_lab PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
# The package's backend source, unmodified, sees GL through glad's header; third-party code gets
# no warnings.
set_source_files_properties(${imgui_backend_sources} PROPERTIES COMPILE_OPTIONS "-include;glad/gl.h;-w")
target_include_directories(crawlerlab_render_lab SYSTEM PUBLIC ${IMGUI_INCLUDE_DIRS} ${CRAWLERLAB_IMGUI_BACKENDS_INCLUDE_DIR})
target_link_libraries(crawlerlab_render_lab PUBLIC crawlerlab_render ${IMGUI_LIBRARIES} glfw)
