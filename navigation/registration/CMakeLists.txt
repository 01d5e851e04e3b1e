# Sources of navigation/registration/ (target_sources(minav_navigation PRIVATE ...)).
