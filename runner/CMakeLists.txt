# runner: running many trainings: a sweep's runs in child processes (--jobs), one run under its
# lock, MPI detection and the MPI sweep, progress lines. The folders they write and read are
# store/'s (store/sweep.h); the commands that start them are ui/'s (ui/sweep_runner.h).
add_library(crawlerlab_runner STATIC
  mpi_launch.cpp
  progress.cpp
  sweep_jobs.cpp
  sweep_run.cpp
)
target_link_libraries(crawlerlab_runner PUBLIC crawlerlab_store crawlerlab_io)

# MPI sweeps (runner/sweep_mpi.h) in a library of their own, so that only the crawlerlab
# executable links MPI; without it `sweep` still runs with --jobs and --shard.
if(CRAWLERLAB_MPI AND MPI_C_FOUND)
  add_library(crawlerlab_sweep_mpi STATIC sweep_mpi.cpp)
  target_link_libraries(crawlerlab_sweep_mpi PUBLIC crawlerlab_runner MPI::MPI_C Threads::Threads)
  # The C API only: mpi.h would otherwise pull in the deprecated C++ bindings and their library.
  target_compile_definitions(crawlerlab_sweep_mpi PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
endif()
