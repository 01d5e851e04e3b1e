#pragma once

#include "core/camera_intrinsics.hpp"

namespace minav::navigation {

/// The camera the navigation stack works with (normalized coordinates of eq. 22-23).
using CameraIntrinsics = minav::CameraIntrinsics;

}  // namespace minav::navigation
