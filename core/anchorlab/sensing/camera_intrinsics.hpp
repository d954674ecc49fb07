#pragma once

namespace anchorlab::sensing {

/// Pinhole intrinsics of one image stream, pixels. Pixel (u, v) has its centre at (u, v); a
/// camera-frame point (x, y, z) (optical frame: x right, y down, z forward, metres) projects to
/// u = fx·x/z + cx, v = fy·y/z + cy.
struct CameraIntrinsics {
  int width = 0;
  int height = 0;
  double fx = 0.0;
  double fy = 0.0;
  double cx = 0.0;
  double cy = 0.0;
};

}  // namespace anchorlab::sensing
