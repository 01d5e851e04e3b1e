# Sources of navigation/control/ (target_sources(minav_navigation PRIVATE ...)).
target_sources(minav_navigation PRIVATE
  lost_guard.cpp
  omega_law.cpp)
