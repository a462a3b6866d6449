# The render sources that compile on every platform: the scenes, the 2D layer, the font, plots,
# PNG files, render targets and ImGui textures (render/assets.h is implemented per platform). The native build (render/CMakeLists.txt) adds
# OSMesa, libav and the GLFW window; the browser build (web/CMakeLists.txt) uses these alone.
set(CRAWLERLAB_RENDER_PORTABLE_SOURCES)
foreach(file
    category_plot.cpp
    colors.cpp
    crawler_legend.cpp
    crawler_scene.cpp
    draw2d.cpp
    font.cpp
    font_atlas.cpp
    gl.cpp
    image.cpp
    kymograph_scene.cpp
    layout.cpp
    layout_record.cpp
    plot.cpp
    png_sink.cpp
    render_target.cpp)
  list(APPEND CRAWLERLAB_RENDER_PORTABLE_SOURCES ${CMAKE_CURRENT_LIST_DIR}/${file})
endforeach()
# The lab's ImGui renderer (Dear ImGui's OpenGL3 backend is added by each build).
set(CRAWLERLAB_RENDER_IMGUI_SOURCES ${CMAKE_CURRENT_LIST_DIR}/imgui_renderer.cpp)
