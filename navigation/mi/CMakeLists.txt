# Sources of navigation/mi/ (target_sources(minav_navigation PRIVATE ...)).
target_sources(minav_navigation PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/mutual_information.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/kernels.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/alignment.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/arena.cpp)
