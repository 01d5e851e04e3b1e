# Benchmarks (Google Benchmark): build/bin/bench_*; they measure speed, tests never do.

# bench_physics: simulated seconds per wall second of the Pioneer 3-DX (engine/physics/).
add_executable(bench_physics bench_physics.cpp)
target_include_directories(bench_physics PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench_physics PRIVATE minav_engine benchmark::benchmark)
minav_target(bench_physics)
# bench_mi: MI kernels, omega derivatives and registration at 640 x 480 (navigation/mi, registration).
add_executable(bench_mi bench_mi.cpp)
target_include_directories(bench_mi PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bench_mi PRIVATE MINAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_mi PRIVATE minav_navigation opencv_imgcodecs benchmark::benchmark)
minav_target(bench_mi)

# bench_mi_visp: the same pairs through ViSP's MI inverse-compositional template tracker, built
# only when ViSP's tt_mi module is installed (Debian libvisp-tt-mi-dev); absent, nothing changes.
find_path(MINAV_VISP_INCLUDE_DIR visp3/tt_mi/vpTemplateTrackerMIInverseCompositional.h
  PATHS /usr/include/x86_64-linux-gnu /usr/include)
find_library(MINAV_VISP_TT_MI_LIBRARY NAMES visp_tt_mi)
find_library(MINAV_VISP_TT_LIBRARY NAMES visp_tt)
find_library(MINAV_VISP_CORE_LIBRARY NAMES visp_core)
if(MINAV_VISP_INCLUDE_DIR AND MINAV_VISP_TT_MI_LIBRARY AND MINAV_VISP_TT_LIBRARY
   AND MINAV_VISP_CORE_LIBRARY)
  message(STATUS "ViSP tt_mi found: building bench_mi_visp")
  # ViSP 3.5 headers do not compile as C++20 (template-id constructors): they stay in one C++17
  # object library that links nothing of minav.
  add_library(minav_visp_runner OBJECT visp_runner.cpp)
  set_target_properties(minav_visp_runner PROPERTIES CXX_STANDARD 17)
  target_include_directories(minav_visp_runner PRIVATE ${PROJECT_SOURCE_DIR})
  target_include_directories(minav_visp_runner SYSTEM PRIVATE ${MINAV_VISP_INCLUDE_DIR})
  add_executable(bench_mi_visp bench_mi_visp.cpp $<TARGET_OBJECTS:minav_visp_runner>)
  target_include_directories(bench_mi_visp PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(bench_mi_visp PRIVATE MINAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(bench_mi_visp PRIVATE minav_navigation opencv_imgcodecs
    benchmark::benchmark ${MINAV_VISP_TT_MI_LIBRARY} ${MINAV_VISP_TT_LIBRARY}
    ${MINAV_VISP_CORE_LIBRARY})
  minav_target(bench_mi_visp)
else()
  message(STATUS "ViSP tt_mi not found: bench_mi_visp skipped")
endif()

# bench_mi_domain: convergence domain of the registration per pyramid depth (prints a table).
add_executable(bench_mi_domain mi_convergence_domain.cpp)
target_include_directories(bench_mi_domain PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bench_mi_domain PRIVATE MINAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_mi_domain PRIVATE minav_navigation opencv_imgcodecs)
minav_target(bench_mi_domain)
add_executable(bench_render bench_render.cpp)
target_include_directories(bench_render PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bench_render PRIVATE MINAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_render PRIVATE minav_engine benchmark::benchmark)
minav_target(bench_render)

# bench_navigation: Navigator::step per frame at 640 x 480 (navigation/memory, localization, control).
add_executable(bench_navigation bench_navigation.cpp)
target_include_directories(bench_navigation PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench_navigation PRIVATE minav_navigation opencv_imgcodecs benchmark::benchmark)
target_compile_definitions(bench_navigation PRIVATE MINAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
minav_target(bench_navigation)
# First writes to memory: 4 kB pages against transparent huge pages (no library).
add_executable(bench_page_faults bench_page_faults.cpp)
minav_target(bench_page_faults)
