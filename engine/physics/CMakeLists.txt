# Sources of engine/physics/ (target_sources(minav_engine PRIVATE ...)).
