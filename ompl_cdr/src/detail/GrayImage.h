// Reading the images of ROS occupancy maps: PGM (P5 binary, P2 ASCII) directly, PNG with libpng.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace ompl_cdr::detail
{
/// An 8-bit image as map_server sees it: the mean of the colour channels per pixel, and the alpha channel
/// (255 where the image has none). Row 0 is the top row.
struct GrayImage
{
    int width{0};
    int height{0};
    std::vector<std::uint8_t> value;
    std::vector<std::uint8_t> alpha;

    std::uint8_t at(int column, int row) const
    {
        return value[static_cast<std::size_t>(row) * width + column];
    }
    std::uint8_t alphaAt(int column, int row) const
    {
        return alpha[static_cast<std::size_t>(row) * width + column];
    }
};

/// Reads a PGM (P5 or P2, any maxval up to 65535, scaled to 0..255) or PNG file, told apart by their
/// first bytes. Throws ScenarioError "file[:line]: field: reason" for a missing file, another format,
/// a malformed header or truncated data.
GrayImage readGrayImage(const std::string& path);
}  // namespace ompl_cdr::detail
