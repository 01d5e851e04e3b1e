# Sources of navigation/localization/ (target_sources(minav_navigation PRIVATE ...)).
target_sources(minav_navigation PRIVATE
  initial_localization.cpp
  key_image_switching.cpp
  path_progress.cpp)
