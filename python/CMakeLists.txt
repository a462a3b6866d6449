# python: the `crawlerlab` Python package (pybind11): the _crawlerlab extension module over the
# C++ libraries, and the pure-Python parts in crawlerlab/ (the package face, envs). Built into
# BUILD/python/crawlerlab, importable with PYTHONPATH=BUILD/python; `cmake --install` puts it
# in CRAWLERLAB_PYTHON_INSTALL_DIR.
pybind11_add_module(crawlerlab_python MODULE NO_EXTRAS
  module.cpp
  params.cpp
  bind_engine.cpp
  bind_learning.cpp
  bind_envs.cpp
  vector_env.cpp
)
set(CRAWLERLAB_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/crawlerlab)
set_target_properties(crawlerlab_python PROPERTIES
  OUTPUT_NAME _crawlerlab
  LIBRARY_OUTPUT_DIRECTORY ${CRAWLERLAB_PYTHON_PACKAGE_DIR})
target_compile_definitions(crawlerlab_python PRIVATE CRAWLERLAB_VERSION="${PROJECT_VERSION}")
target_link_libraries(crawlerlab_python PRIVATE crawlerlab_playback crawlerlab_store crawlerlab_learning crawlerlab_engine)
if(CRAWLERLAB_BUILD_RENDER)
  target_sources(crawlerlab_python PRIVATE bind_render.cpp)
  target_link_libraries(crawlerlab_python PRIVATE crawlerlab_playback_render crawlerlab_render)
  target_compile_definitions(crawlerlab_python PRIVATE CRAWLERLAB_PYTHON_RENDER=1)
endif()

# The python the module is built for: scripts/test.sh runs pytest with it.
file(WRITE ${PROJECT_BINARY_DIR}/python/python-executable "${Python3_EXECUTABLE}\n")

# The pure-Python files beside the module (copied again whenever they change).
file(GLOB CRAWLERLAB_PYTHON_FILES RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS crawlerlab/*.py)
foreach(f ${CRAWLERLAB_PYTHON_FILES})
  configure_file(${f} ${PROJECT_BINARY_DIR}/python/${f} COPYONLY)
endforeach()

set(CRAWLERLAB_PYTHON_INSTALL_DIR "lib/python3.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where `cmake --install` puts the crawlerlab package (relative to the prefix; on Debian's path for /usr/local)")
install(TARGETS crawlerlab_python LIBRARY DESTINATION ${CRAWLERLAB_PYTHON_INSTALL_DIR}/crawlerlab)
install(FILES ${CRAWLERLAB_PYTHON_FILES} DESTINATION ${CRAWLERLAB_PYTHON_INSTALL_DIR}/crawlerlab)
