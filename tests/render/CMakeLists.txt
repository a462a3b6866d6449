# Render checks: golden images (exact bytes per GL renderer), kymograph pixels against the
# recorded bits, MP4 decoding and determinism, and the video/kymograph/strip commands.
# Regenerate the golden images with: CRAWLERLAB_UPDATE_GOLDEN=1 ctest -L render
# (on mismatch, the actual image and a diff go to <build>/tests/render/output/).
crawlerlab_test(render_tests
  SOURCES golden_test.cpp draw2d_test.cpp kymograph_test.cpp video_test.cpp yuv_test.cpp shared_library_test.cpp
          pixel_storage_test.cpp theme_test.cpp font_test.cpp render_fixture.cpp
  LIBS crawlerlab_render crawlerlab_learning PkgConfig::LIBAV
  LABELS render)
target_compile_definitions(render_tests PRIVATE
  CRAWLERLAB_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  CRAWLERLAB_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")

if(TARGET crawlerlab_playback_render)
  crawlerlab_test(video_writer_tests
    SOURCES video_writer_test.cpp render_fixture.cpp
    LIBS crawlerlab_playback_render crawlerlab_learning PkgConfig::LIBAV
    LABELS render)
  target_compile_definitions(video_writer_tests PRIVATE
    CRAWLERLAB_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
    CRAWLERLAB_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
endif()

# No overlaps in any picture (layout_test.cpp): videos, strips and kymographs drawn here, the
# figures of `reproduce all --quick` by the command; about 35 s on 2 cores, most of it the
# reproduce runs' training.
if(TARGET crawlerlab_playback_render AND TARGET crawlerlab)
  crawlerlab_test(layout_tests
    SOURCES layout_test.cpp render_fixture.cpp
    LIBS crawlerlab_playback_render crawlerlab_learning
    LABELS render)
  target_compile_definitions(layout_tests PRIVATE
    CRAWLERLAB_EXE="$<TARGET_FILE:crawlerlab>"
    CRAWLERLAB_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
    CRAWLERLAB_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
  add_dependencies(layout_tests crawlerlab)
endif()

crawlerlab_test(plot_tests
  SOURCES plot_test.cpp render_fixture.cpp
  LIBS crawlerlab_render crawlerlab_learning
  LABELS render)
target_compile_definitions(plot_tests PRIVATE
  CRAWLERLAB_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  CRAWLERLAB_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")

if(TARGET crawlerlab)
  crawlerlab_test(render_cli_tests
    SOURCES cli_test.cpp ../cli/run_cli.cpp
    LIBS crawlerlab_engine crawlerlab_io PkgConfig::LIBAV nlohmann_json::nlohmann_json
    LABELS render)
  target_include_directories(render_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../cli)
  target_compile_definitions(render_cli_tests PRIVATE
    CRAWLERLAB_EXE="$<TARGET_FILE:crawlerlab>"
    CRAWLERLAB_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
  add_dependencies(render_cli_tests crawlerlab)
endif()
