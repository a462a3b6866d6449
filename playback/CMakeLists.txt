# playback: a crawler played by a controller and recorded (playback.h), video specs
# (videos/*.toml: video_spec.h), and the frame loops that draw what is played into a PNG strip
# or an MP4 (strip_writer.h, video_writer.h). Between store and render below and the
# `crawlerlab` commands and the Python module above; neither render nor store knows it.

# The pieces that need no GL: the commands, the Python module and fuzz/ share them.
add_library(crawlerlab_playback STATIC
  playback.cpp
  video_spec.cpp
)
target_link_libraries(crawlerlab_playback PUBLIC crawlerlab_store tomlplusplus::tomlplusplus)

if(CRAWLERLAB_BUILD_RENDER)
  # The frame loops of `video` and `strip` (and of the Python module's write_video and strip).
  add_library(crawlerlab_playback_render STATIC strip_writer.cpp video_writer.cpp)
  target_link_libraries(crawlerlab_playback_render PUBLIC crawlerlab_playback crawlerlab_render)
endif()
