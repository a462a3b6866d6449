# The lab's sources that compile on every platform: its model, panel, views, exports and one
# frame (lab_frame.h). Each platform adds its own loop: lab_app.cpp natively (window or OSMesa),
# web/ in the browser; and the MP4 recording (libav) is native only.
set(CRAWLERLAB_LAB_PORTABLE_SOURCES)
foreach(file
    curve_plot.cpp
    greedy_speed.cpp
    lab_export.cpp
    lab_frame.cpp
    lab_link.cpp
    lab_panel.cpp
    lab_state.cpp
    lab_status.cpp
    lab_style.cpp
    lab_views.cpp
    policy_table.cpp
    speed_run.cpp
    training_curves.cpp
    training_panel.cpp
    trainer_thread.cpp
    view_layout.cpp)
  list(APPEND CRAWLERLAB_LAB_PORTABLE_SOURCES ${CMAKE_CURRENT_LIST_DIR}/${file})
endforeach()
