#include "tools/bench/visp_runner.hpp"

#include <visp3/core/vpImage.h>
#include <visp3/core/vpImagePoint.h>
#include <visp3/tt/vpTemplateTrackerWarpTranslation.h>
#include <visp3/tt_mi/vpTemplateTrackerMIInverseCompositional.h>

#include <vector>

namespace minav::bench {

namespace {
vpImage<unsigned char> to_visp(const unsigned char* data, int width, int height) {
  vpImage<unsigned char> img(static_cast<unsigned int>(height), static_cast<unsigned int>(width));
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x)
      img[y][x] = data[y * width + x];
  }
  return img;
}
}  // namespace

VispResult visp_register(const unsigned char* a, const unsigned char* b, int width, int height,
                         int bins, int levels) {
  const vpImage<unsigned char> ia = to_visp(a, width, height);
  const vpImage<unsigned char> ib = to_visp(b, width, height);
  vpTemplateTrackerWarpTranslation warp;
  vpTemplateTrackerMIInverseCompositional tracker(&warp);
  tracker.setBspline(vpTemplateTrackerMI::BSPLINE_FOURTH_ORDER);
  tracker.setNc(bins);
  tracker.setPyramidal(static_cast<unsigned int>(levels), 0);  // down to full resolution
  tracker.setSampling(1, 1);
  tracker.setIterationMax(200);
  tracker.setLambda(0.001);
  const double m = 24.0;
  const double r = height - 1.0 - m, c = width - 1.0 - m;
  const std::vector<vpImagePoint> pts = {vpImagePoint(m, m), vpImagePoint(m, c),
                                         vpImagePoint(r, c), vpImagePoint(m, m),
                                         vpImagePoint(r, c), vpImagePoint(r, m)};
  tracker.initFromPoints(ia, pts);
  tracker.track(ib);
  const vpColVector p = tracker.getp();
  return VispResult{p[0], p[1]};
}

}  // namespace minav::bench
