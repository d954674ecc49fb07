#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <anchorlab/classification/labelled_segment.hpp>

namespace anchorlab::classification {

/// Name of the index file of a segment directory.
inline constexpr const char* kSegmentIndexName = "segments.csv";
/// Its header line, exactly.
inline constexpr const char* kSegmentIndexHeader = "file,label,size_x_m,size_y_m,size_z_m";

/// Reads a directory of labelled segments (format in models/README.md, "Segment
/// directories"): `DIR/segments.csv` lists, one segment a line, a PNG file relative to DIR, its
/// label and its 3-D box extents in metres; each PNG is an 8- or 16-bit RGBA image of the
/// segment's bounding box whose alpha is the mask (non-zero inside). The colour histogram is
/// computed from the masked pixels. Throws InputError naming the file (and line and column) for
/// a missing index, a wrong header, a malformed line, a missing or unreadable image, an image
/// without alpha or with an empty mask, or a directory without segments.
std::vector<LabelledSegment> readSegmentDirectory(const std::string& directory);

/// Writes `segments` as a segment directory (created when absent): one PNG per segment named
/// `<label>_<n>.png` and the index. Throws InputError naming the path when it cannot write, or
/// a label that the format cannot hold (empty, or with a comma, quote or line break).
void writeSegmentDirectory(const std::string& directory,
                           const std::vector<LabelledSegment>& segments);

/// The segment's patch as a PNG, RGBA with the mask as alpha (the format of a segment
/// directory's images). Throws std::invalid_argument for a patch that is not CV_8UC3 with a
/// CV_8UC1 mask of its size.
std::vector<std::uint8_t> encodeSegmentImage(const LabelledSegment& segment);

/// Sets `segment`'s patch and mask from such a PNG (8- or 16-bit RGBA). Throws InputError
/// naming `where` for bytes that are not an image, an image without alpha or an empty mask.
void decodeSegmentImage(const std::vector<std::uint8_t>& png, const std::string& where,
                        LabelledSegment& segment);

}  // namespace anchorlab::classification
