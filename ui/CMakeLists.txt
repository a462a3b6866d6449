# ui: the crawlerlab executable (CLI commands and the ImGui lab). It composes library pieces;
# no physics and no learning maths here.

add_library(crawlerlab_cli STATIC
  cli.cpp
  policy_arg.cpp
)
target_link_libraries(crawlerlab_cli PUBLIC crawlerlab_store CLI11::CLI11 nlohmann_json::nlohmann_json
                      tomlplusplus::tomlplusplus)

# The interactive lab (ui/lab): its model, panel and frame loop, a library so tests drive it.
add_library(crawlerlab_lab STATIC
  lab/lab_app.cpp
  lab/lab_panel.cpp
  lab/lab_state.cpp
  lab/lab_style.cpp
  lab/lab_views.cpp
  lab/policy_table.cpp
  lab/training_panel.cpp
  lab/trainer_thread.cpp
  lab/view_layout.cpp
)
target_link_libraries(crawlerlab_lab PUBLIC crawlerlab_cli crawlerlab_render_lab Threads::Threads)

add_executable(crawlerlab
  main.cpp
  cmd_ui.cpp
  cmd_bench.cpp
  cmd_simulate.cpp
  cmd_train.cpp
  cmd_eval.cpp
  cmd_kymograph.cpp
  cmd_strip.cpp
  cmd_video.cpp
  cmd_reproduce.cpp
  reproduce/appendix.cpp
  reproduce/appendix_data.cpp
  reproduce/fig2.cpp
  reproduce/fig2_data.cpp
  reproduce/fig3.cpp
  reproduce/fig3_data.cpp
  reproduce/fig4.cpp
  reproduce/fig4_data.cpp
  reproduce/fig5.cpp
  reproduce/fig5_data.cpp
  reproduce/fig6.cpp
  reproduce/fig6_data.cpp
  reproduce/report.cpp
  reproduce/runs.cpp
  playback.cpp
  video_spec.cpp
)
target_link_libraries(crawlerlab PRIVATE crawlerlab_cli crawlerlab_lab crawlerlab_render crawlerlab_benchmarks benchmark::benchmark Threads::Threads)
