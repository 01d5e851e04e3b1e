# Sources of engine/sweep/ (target_sources(minav_engine PRIVATE ...)).
# Sweep files (strict YAML), their tasks, the sweep folder's manifest and the merged report.
target_sources(minav_engine PRIVATE
  sweep_spec.cpp
  sweep_tasks.cpp
  sweep_report.cpp
  sweep_pages.cpp)
