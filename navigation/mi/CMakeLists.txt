# Sources of navigation/mi/ (target_sources(minav_navigation PRIVATE ...)).
