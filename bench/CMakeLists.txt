file(GLOB SEAMNET_BENCH_SOURCES CONFIGURE_DEPENDS *_bench.cpp)
foreach(src ${SEAMNET_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  # Everything links seamnet_nn (which brings seamnet_core): network benchmarks need it.
  target_link_libraries(${name} PRIVATE seamnet_nn benchmark::benchmark)
endforeach()
target_compile_definitions(predict_bench PRIVATE SEAMNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
