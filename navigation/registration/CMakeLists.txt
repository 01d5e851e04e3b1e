# Sources of navigation/registration/ (target_sources(minav_navigation PRIVATE ...)).
target_sources(minav_navigation PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/registration.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/search.cpp)
