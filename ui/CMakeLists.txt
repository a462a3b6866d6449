# ui: the crawlerlab executable (CLI commands and the ImGui lab). It composes library pieces;
# no physics and no learning maths here.

# The command-line pieces that need no GL (exit codes, JSON output, progress, the playback
# options): a library so that the commands and the lab share them.
add_library(crawlerlab_cli STATIC
  cli.cpp
  playback_options.cpp
)
target_link_libraries(crawlerlab_cli PUBLIC crawlerlab_playback crawlerlab_store CLI11::CLI11 nlohmann_json::nlohmann_json
                      tomlplusplus::tomlplusplus)

# The commands that need no GL; with CRAWLERLAB_BUILD_RENDER=OFF they are the whole program.
add_executable(crawlerlab
  main.cpp
  cmd_bench.cpp
  cmd_simulate.cpp
  cmd_train.cpp
  cmd_eval.cpp
  cmd_sweep.cpp
  sweep_runner.cpp
)
target_link_libraries(crawlerlab PRIVATE crawlerlab_cli crawlerlab_runner crawlerlab_benchmarks benchmark::benchmark Threads::Threads)
if(TARGET crawlerlab_sweep_mpi)
  # `sweep` under mpirun: rank 0 hands out the runs (runner/sweep_mpi.h).
  target_link_libraries(crawlerlab PRIVATE crawlerlab_sweep_mpi)
  target_compile_definitions(crawlerlab PRIVATE CRAWLERLAB_WITH_MPI=1)
endif()

if(CRAWLERLAB_BUILD_RENDER)
  # The interactive lab (ui/lab): its model, panel and frame loop, a library so tests drive it.
  include(${CMAKE_CURRENT_SOURCE_DIR}/lab/sources.cmake)
  add_library(crawlerlab_lab STATIC
    ${CRAWLERLAB_LAB_PORTABLE_SOURCES}
    lab/lab_app.cpp
    lab/lab_recording.cpp
  )
  target_link_libraries(crawlerlab_lab PUBLIC crawlerlab_cli crawlerlab_render_lab Threads::Threads)

  # The commands that draw: video, kymograph, strip, ui and reproduce (its figures are plots).
  target_sources(crawlerlab PRIVATE
    cmd_ui.cpp
    cmd_kymograph.cpp
    cmd_strip.cpp
    cmd_video.cpp
    cmd_reproduce.cpp
    picture_options.cpp
    reproduce/appendix.cpp
    reproduce/appendix_data.cpp
    reproduce/fig2.cpp
    reproduce/fig2_data.cpp
    reproduce/fig3.cpp
    reproduce/ensemble.cpp
    reproduce/fig3_data.cpp
    reproduce/fig4.cpp
    reproduce/fig4_data.cpp
    reproduce/fig4_seeds.cpp
    reproduce/fig5.cpp
    reproduce/fig5_data.cpp
    reproduce/fig5_seeds.cpp
    reproduce/fig6.cpp
    reproduce/fig6_data.cpp
    reproduce/figure_image.cpp
    reproduce/plan.cpp
    reproduce/points.cpp
    reproduce/report.cpp
    reproduce/runs.cpp
  )
  target_link_libraries(crawlerlab PRIVATE crawlerlab_lab crawlerlab_playback_render crawlerlab_render)
  target_compile_definitions(crawlerlab PRIVATE CRAWLERLAB_WITH_RENDER=1)
endif()
