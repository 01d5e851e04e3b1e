add_subdirectory(minav)
if(MINAV_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
