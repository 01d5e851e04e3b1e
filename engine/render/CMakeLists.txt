# Sources of engine/render/ (target_sources(minav_engine PRIVATE ...)).
