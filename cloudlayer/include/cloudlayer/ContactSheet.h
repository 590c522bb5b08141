#pragma once
// The contact sheet of a run's report (issue #6): a grid of thumbnails of the frames a run wrote,
// so that the whole flight can be seen at a glance. Which frames, the grid, and the pixels are
// pure functions here; sim_demo reads the frames and writes the PNG.
//
// Frames are chosen evenly over the written ones, always with the first and the last; the grid
// is about as wide as it is tall for the thumbnails' aspect (at most `maxColumns` wide). A
// thumbnail is the frame reduced by a box filter (each thumbnail pixel the mean of the source
// pixels whose centres fall in it), so no aliasing shimmer from dropping pixels.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "cloudlayer/ImageMetrics.h"

namespace cloudlayer
{

/// Indices (ascending, distinct) of at most `maxThumbnails` (>= 1) of `count` frames, spread
/// evenly, the first and the last included when `maxThumbnails` >= 2. Empty when `count` is 0.
/// Throws InputError when `maxThumbnails` is 0.
std::vector<std::size_t> chooseContactSheetFrames(std::size_t count, std::size_t maxThumbnails);

struct ContactSheetLayout
{
  int columns = 0;
  int rows = 0;
  int thumbWidth = 0;  ///< pixels
  int thumbHeight = 0; ///< pixels, keeping the frame's aspect (at least 1)
  int gap = 0;         ///< pixels between thumbnails and around the sheet
  int width = 0;       ///< of the whole sheet
  int height = 0;
};

/// The grid for `count` (>= 1) thumbnails of `thumbWidth` (>= 1, at most the frame's width)
/// pixels wide cut from frames of `frameWidth` x `frameHeight` (>= 1): the column count in
/// [1, maxColumns] that makes the sheet closest to square. Throws InputError for a zero count or
/// non-positive sizes.
ContactSheetLayout contactSheetLayout(std::size_t count, int frameWidth, int frameHeight,
  int thumbWidth, int maxColumns = 6, int gap = 4);

/// The sheet's pixels (RGB, background `background`): frame k of `frames` reduced into cell k,
/// left to right, then row by row from the top as the sheet is seen. `rowsBottomUp`: the frames'
/// rows (and so the sheet's) are stored bottom to top, as GL reads them back. Every frame must
/// have the given frame size and 3 channels; throws InputError otherwise or when there are more
/// frames than cells.
std::vector<std::uint8_t> composeContactSheet(std::span<const ImageView8> frames,
  const ContactSheetLayout& layout, int frameWidth, int frameHeight,
  const std::uint8_t background[3], bool rowsBottomUp);

/// `image` (3 channels) reduced to `width` x `height` (>= 1, at most the image's size) by a box
/// filter. Throws InputError for a bad size or channel count.
std::vector<std::uint8_t> boxReduce(const ImageView8& image, int width, int height);

} // namespace cloudlayer
