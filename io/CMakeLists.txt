# io: file formats (atomic writes, NPY, CSV, number formats). std only; every module that
# writes files uses it, and it knows nothing of crawlers.
add_library(crawlerlab_io STATIC
  atomic_file.cpp
  binary.cpp
  file_lock.cpp
  csv.cpp
  npy.cpp
  output_path.cpp
  peak_memory.cpp
)
target_include_directories(crawlerlab_io PUBLIC ${PROJECT_SOURCE_DIR})
