# Sources of navigation/mi/ (target_sources(minav_navigation PRIVATE ...)).
target_sources(minav_navigation PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/mutual_information.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/reference_evaluation.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/kernels.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/histogram_mi.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/alignment.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/arena.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/zoom_warp.cpp)

# The histogram kernels compiled for AVX2 (x86-64 CPUs of the last decade, e.g. the AMD EPYC CI machines):
# their row passes run 8 floats wide. Every vector operation there is element-wise (no
# reassociated sums) and contraction into FMA is disabled, so the results are bit for bit those
# of the SSE2 build. A binary built with it needs an AVX2 CPU (Intel Haswell, AMD Excavator or
# later); -DMINAV_AVX2=OFF builds for any x86-64.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-mavx2 MINAV_COMPILER_HAS_AVX2)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND MINAV_COMPILER_HAS_AVX2)
  set(_minav_avx2_default ON)
else()
  set(_minav_avx2_default OFF)
endif()
option(MINAV_AVX2 "Compile the MI histogram kernels for AVX2 (x86-64)" ${_minav_avx2_default})
if(MINAV_AVX2)
  # EIGEN_MAX_ALIGN_BYTES=16: Eigen's fixed-size types keep the SSE layout (an AVX build aligns
  # them to 32 bytes), so the file shares ReferenceImage and friends with the rest of minav.
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/kernels.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/zoom_warp.cpp TARGET_DIRECTORY minav_navigation PROPERTIES COMPILE_OPTIONS "-mavx2;-ffp-contract=off"
    COMPILE_DEFINITIONS "EIGEN_MAX_ALIGN_BYTES=16")
endif()
message(STATUS "MI kernels for AVX2 (MINAV_AVX2): ${MINAV_AVX2}")
