#pragma once

#include <anchorlab/config/config.hpp>
#include <anchorlab/perception/segmentation_params.hpp>

namespace anchorlab::config {

/// Reads `perception.segmentation` (and its `workspace`) into `params`. Throws InputError
/// naming the key for a wrong type, an out-of-range value or an unknown key.
void readSegmentationParams(const Config& config, perception::SegmentationParams& params);

}  // namespace anchorlab::config
