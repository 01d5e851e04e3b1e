# Sources of navigation/memory/ (target_sources(minav_navigation PRIVATE ...)).
# yaml-cpp reads and writes map.yaml; it stays private to the library (no yaml-cpp type in a header).
if(NOT TARGET yaml-cpp)
  find_package(yaml-cpp REQUIRED)
endif()
target_sources(minav_navigation PRIVATE
  key_image_map.cpp
  key_image_selection.cpp
  map_io.cpp)
target_link_libraries(minav_navigation PRIVATE yaml-cpp)
target_sources(minav_navigation PRIVATE mi_comparator.cpp task_thread.cpp zoom_tracking.cpp)
