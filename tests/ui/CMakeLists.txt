# The interactive lab: the window draws the panel and the crawler (a screenshot under xvfb-run,
# and the same frame headless), and the panel logic driven through ImGui with no window.
if(TARGET crawlerlab_lab)
  crawlerlab_test(lab_panel_tests
    SOURCES lab_panel_test.cpp lab_state_test.cpp lab_training_test.cpp curve_plot_test.cpp lab_link_test.cpp
    LIBS crawlerlab_lab
    LABELS ui)

  # Serial: the window test opens the suite's Xvfb display, which refused it now and then
  # ("Failed to open display :99") while the long reproduce test ran beside it.
  crawlerlab_test(lab_window_tests SERIAL
    SOURCES lab_window_test.cpp
    LIBS crawlerlab_render
    LABELS ui)
  target_compile_definitions(lab_window_tests PRIVATE
    CRAWLERLAB_EXE="$<TARGET_FILE:crawlerlab>"
    CRAWLERLAB_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
  add_dependencies(lab_window_tests crawlerlab)
endif()
