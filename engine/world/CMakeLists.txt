# Sources of engine/world/ (target_sources(minav_engine PRIVATE ...)).
