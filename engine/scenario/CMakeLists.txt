# Sources of engine/scenario/ (target_sources(minav_engine PRIVATE ...)).
