# Test suites mirror the modules; benchmarks live in tests/bench.
find_package(GTest REQUIRED)
include(GoogleTest)

# crawlerlab_test(NAME [SERIAL] SOURCES... LIBS libs...): one GoogleTest executable, its tests in CTest.
# SERIAL: its tests run alone (RUN_SERIAL), for tests that share the suite's X display.
function(crawlerlab_test name)
  cmake_parse_arguments(T "SERIAL" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main Threads::Threads)
  set(serial FALSE)
  if(T_SERIAL)
    set(serial TRUE)
  endif()
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       PROPERTIES LABELS "${T_LABELS}" RUN_SERIAL ${serial} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(io)
add_subdirectory(engine)
add_subdirectory(learning)
add_subdirectory(store)
if(TARGET crawlerlab_render AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()
add_subdirectory(ui)
add_subdirectory(cli)
if(TARGET crawlerlab_render)
  add_subdirectory(reproduce)
endif()
add_subdirectory(sweep)
