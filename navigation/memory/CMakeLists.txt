# Sources of navigation/memory/ (target_sources(minav_navigation PRIVATE ...)).
