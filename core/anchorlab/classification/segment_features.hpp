#pragma once

#include <string>
#include <vector>

#include <anchorlab/classification/classifier.hpp>

namespace anchorlab::classification {

/// The feature vector the feature classifier sees of one segment, layout version
/// `kFeatureLayoutVersion`. Every feature is scale-free or in metres, so segments from the
/// simulator, from PCL perception and from a user's segment directory compare alike.
///
/// | index    | feature                                                                      |
/// | -------- | ---------------------------------------------------------------------------- |
/// | 0–2      | 3-D box extents sorted largest first, e0 ≥ e1 ≥ e2, metres                   |
/// | 3, 4     | e1 / e0 and e2 / e0 (elongation, flatness; 0 when e0 = 0)                    |
/// | 5        | the third extent as given (`size_m.z`: the height in a z-up target frame)    |
/// | 6        | mask fill ratio: mask pixels / pixels of the patch (its 2-D bounding box)    |
/// | 7        | 2-D aspect: patch width / height                                             |
/// | 8–10     | fill ratio of the top, middle and bottom third of the patch's rows           |
/// | 11–13    | fill ratio of the left, middle and right third of the patch's columns        |
/// | 14, 15   | mean of (cos h, sin h) · s over the mask's pixels: hue direction and strength |
/// | 16, 17   | mean and standard deviation of saturation over the mask, [0, 1]              |
/// | 18, 19   | mean and standard deviation of value over the mask, [0, 1]                   |
/// | 20–31    | hue marginal of the colour histogram (12 bins of 30°, bin 0 on red)          |
/// | 32–35    | saturation marginal (4 bins), 36–39 value marginal (4 bins)                  |
/// | 40–231   | the 192-bin joint HSV colour histogram (anchoring/color_histogram.hpp)       |
///
/// The colour histogram is the percept's own (`attributes->color_histogram`) when it has the
/// 192-bin layout, otherwise it is computed from the patch's masked pixels, as the attribute
/// extractor would. HSV of a pixel: OpenCV's float BGR → HSV (hue in degrees).
inline constexpr int kFeatureLayoutVersion = 1;
/// Length of the feature vector.
inline constexpr int kFeatureCount = 232;

/// Names of the features, one per index (e.g. "extent_0_m", "hist_17"), for metadata and
/// reports.
const std::vector<std::string>& featureNames();

/// The features of `input`. Needs a CV_8UC3 patch, a CV_8UC1 mask of its size with at least one
/// pixel set, and attributes (for the 3-D size). Throws std::runtime_error naming what is
/// missing or inconsistent (the Classifier contract: the caller may fall back).
std::vector<float> segmentFeatures(const ClassifierInput& input);

}  // namespace anchorlab::classification
