# Sources of navigation/localization/ (target_sources(minav_navigation PRIVATE ...)).
