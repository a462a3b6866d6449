# store: what runs leave on disk and read back (recordings; run folders, configurations and
# policy files as they move here). Depends on engine, learning and io.
add_library(crawlerlab_store STATIC
  recording.cpp
)
target_link_libraries(crawlerlab_store PUBLIC crawlerlab_learning crawlerlab_io)
