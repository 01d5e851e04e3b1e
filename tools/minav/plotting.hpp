#pragma once

#include <filesystem>

namespace minav::cli {

/// Draws the plots of a run folder with tools/plot/plot_run.py (matplotlib, run by
/// /usr/bin/python3 when it exists, else python3 from PATH; MINAV_PYTHON overrides). A failure
/// to plot is reported as a warning: the run's files and verdict stand without the figures.
/// Returns whether the plots were written.
bool plot_run(const std::filesystem::path& run_dir);

}  // namespace minav::cli
