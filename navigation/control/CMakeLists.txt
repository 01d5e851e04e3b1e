# Sources of navigation/control/ (target_sources(minav_navigation PRIVATE ...)).
