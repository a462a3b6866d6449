# The interactive lab: the window draws the panel and the crawler (a screenshot under xvfb-run,
# and the same frame headless), and the panel logic driven through ImGui with no window.
if(TARGET crawlerlab_lab)
  crawlerlab_test(lab_panel_tests
    SOURCES lab_panel_test.cpp lab_state_test.cpp
    LIBS crawlerlab_lab
    LABELS ui)

  crawlerlab_test(lab_window_tests
    SOURCES lab_window_test.cpp
    LIBS crawlerlab_render
    LABELS ui)
  target_compile_definitions(lab_window_tests PRIVATE
    CRAWLERLAB_EXE="$<TARGET_FILE:crawlerlab>"
    CRAWLERLAB_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
  add_dependencies(lab_window_tests crawlerlab)
endif()

# Policy files (ui/policy_file.h): round trips for every architecture and errors naming the field.
crawlerlab_test(policy_file_tests
  SOURCES policy_file_test.cpp
  LIBS crawlerlab_cli
  LABELS ui)
