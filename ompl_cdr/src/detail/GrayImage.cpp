#include "GrayImage.h"

#include <png.h>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>

#include "ompl_cdr/Scenario.h"
#include "ompl_cdr/ScenarioLimits.h"

namespace ompl_cdr::detail
{
namespace
{
[[noreturn]] void fail(const std::string& path, std::size_t line, const std::string& field,
                       const std::string& reason)
{
    throw ScenarioError(path + (line > 0 ? ":" + std::to_string(line) : "") + ": " + field + ": " + reason);
}

/// Larger images are refused before their pixels are allocated (a map's limits, docs/scenarios.md).
void checkSize(const std::string& path, std::size_t line, long long width, long long height)
{
    const std::string size = std::to_string(width) + " x " + std::to_string(height);
    if (width <= 0 || height <= 0)
        fail(path, line, "size", "width and height must be positive, got " + size);
    if (width > limits::maxMapSide || height > limits::maxMapSide)
        fail(path, line, "size",
             size + " pixels: a side is more than the " + std::to_string(limits::maxMapSide) +
                 " cells a map side may have");
    if (static_cast<std::size_t>(width * height) > limits::maxMapCells)
        fail(
            path, line, "size",
            size + " pixels, more than the " + std::to_string(limits::maxMapCells) + " cells a map may have");
}

/// The whitespace-separated numbers of a PGM, skipping '#' comments, with the line each starts on.
class PgmTokens
{
public:
    PgmTokens(const std::string& path, const std::string& bytes) : path_(path), bytes_(bytes) {}

    long long number(const std::string& field, long long lo, long long hi)
    {
        skipSpaceAndComments();
        const std::size_t start = pos_;
        while (pos_ < bytes_.size() && std::isdigit(static_cast<unsigned char>(bytes_[pos_])))
            ++pos_;
        if (pos_ == start)
            fail(path_, line_, field,
                 pos_ >= bytes_.size() ? "the file ends early"
                                       : "expected a number, got '" + bytes_.substr(start, 8) + "'");
        if (pos_ - start > 12)
            fail(path_, line_, field, "number too large");
        const long long v = std::stoll(bytes_.substr(start, pos_ - start));
        if (v < lo || v > hi)
            fail(path_, line_, field,
                 "must be in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " +
                     std::to_string(v));
        return v;
    }

    /// After the header's maxval: exactly one whitespace byte, then the binary raster.
    std::size_t rasterStart()
    {
        if (pos_ >= bytes_.size() || !std::isspace(static_cast<unsigned char>(bytes_[pos_])))
            fail(path_, line_, "maxval", "expected one whitespace character before the raster");
        return pos_ + 1;
    }

    std::size_t line() const { return line_; }

private:
    void skipSpaceAndComments()
    {
        while (pos_ < bytes_.size())
        {
            const char c = bytes_[pos_];
            if (c == '#')
                while (pos_ < bytes_.size() && bytes_[pos_] != '\n')
                    ++pos_;
            else if (std::isspace(static_cast<unsigned char>(c)))
            {
                line_ += c == '\n';
                ++pos_;
            }
            else
                return;
        }
    }

    const std::string& path_;
    const std::string& bytes_;
    std::size_t pos_{2};  // after the magic number
    std::size_t line_{1};
};

GrayImage readPgm(const std::string& path, const std::string& bytes)
{
    const bool ascii = bytes[1] == '2';
    PgmTokens tokens(path, bytes);
    GrayImage image;
    image.width = static_cast<int>(tokens.number("width", 1, 1'000'000));
    image.height = static_cast<int>(tokens.number("height", 1, 1'000'000));
    checkSize(path, tokens.line(), image.width, image.height);
    const long long maxval = tokens.number("maxval", 1, 65535);
    const std::size_t pixels = static_cast<std::size_t>(image.width) * image.height;
    image.value.resize(pixels);
    image.alpha.assign(pixels, 255);
    auto scaled = [maxval](long long v)
    { return static_cast<std::uint8_t>((v * 255 + maxval / 2) / maxval); };
    if (ascii)
    {
        for (std::size_t i = 0; i < pixels; ++i)
            image.value[i] = scaled(tokens.number("pixel " + std::to_string(i), 0, maxval));
        return image;
    }
    const std::size_t start = tokens.rasterStart();
    const std::size_t bytesPerSample = maxval > 255 ? 2 : 1;
    if (bytes.size() < start + pixels * bytesPerSample)
        fail(path, 0, "raster",
             "truncated: expected " + std::to_string(pixels * bytesPerSample) + " bytes of pixels, got " +
                 std::to_string(bytes.size() - start));
    for (std::size_t i = 0; i < pixels; ++i)
    {
        const auto* p = reinterpret_cast<const unsigned char*>(bytes.data() + start + i * bytesPerSample);
        const long long v = bytesPerSample == 2 ? (p[0] << 8 | p[1]) : p[0];
        if (v > maxval)
            fail(path, 0, "raster", "pixel " + std::to_string(i) + " is above maxval");
        image.value[i] = scaled(v);
    }
    return image;
}

/// libpng reports errors through a callback that must not return; it jumps back to readPng().
struct PngReader
{
    std::string error;
    FILE* file{nullptr};
    png_structp png{nullptr};
    png_infop info{nullptr};
    std::vector<png_byte> data;
    std::vector<png_bytep> rows;

    ~PngReader()
    {
        if (png)
            png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
        if (file)
            std::fclose(file);
    }

    static void onError(png_structp png, png_const_charp message)
    {
        static_cast<PngReader*>(png_get_error_ptr(png))->error = message;
        png_longjmp(png, 1);
    }
    static void onWarning(png_structp, png_const_charp) {}
};

GrayImage readPng(const std::string& path)
{
    auto reader = std::make_unique<PngReader>();
    PngReader* const r = reader.get();
    r->file = std::fopen(path.c_str(), "rb");
    if (!r->file)
        fail(path, 0, "image", "cannot open the file");
    r->png = png_create_read_struct(PNG_LIBPNG_VER_STRING, r, &PngReader::onError, &PngReader::onWarning);
    if (r->png)
        r->info = png_create_info_struct(r->png);
    if (!r->png || !r->info)
        fail(path, 0, "image", "libpng could not start");
    if (setjmp(png_jmpbuf(r->png)))
        fail(path, 0, "image", "not a readable PNG: " + r->error);
    png_init_io(r->png, r->file);
    png_read_info(r->png, r->info);
    const png_uint_32 width = png_get_image_width(r->png, r->info);
    const png_uint_32 height = png_get_image_height(r->png, r->info);
    checkSize(path, 0, width, height);
    // Raw 8-bit samples as map_server reads them: palettes and low bit depths expanded, no gamma.
    png_set_expand(r->png);
    png_set_strip_16(r->png);
    png_set_interlace_handling(r->png);
    png_read_update_info(r->png, r->info);
    const int channels = png_get_channels(r->png, r->info);
    const std::size_t rowBytes = png_get_rowbytes(r->png, r->info);
    r->data.resize(rowBytes * height);
    r->rows.resize(height);
    for (png_uint_32 y = 0; y < height; ++y)
        r->rows[y] = r->data.data() + y * rowBytes;
    png_read_image(r->png, r->rows.data());
    png_read_end(r->png, nullptr);

    GrayImage image;
    image.width = static_cast<int>(width);
    image.height = static_cast<int>(height);
    image.value.resize(static_cast<std::size_t>(width) * height);
    image.alpha.assign(image.value.size(), 255);
    const bool hasAlpha = channels == 2 || channels == 4;
    const int colours = hasAlpha ? channels - 1 : channels;
    for (png_uint_32 y = 0; y < height; ++y)
        for (png_uint_32 x = 0; x < width; ++x)
        {
            const png_byte* p = r->rows[y] + static_cast<std::size_t>(x) * channels;
            int sum = 0;
            for (int k = 0; k < colours; ++k)
                sum += p[k];
            const std::size_t i = static_cast<std::size_t>(y) * width + x;
            image.value[i] = static_cast<std::uint8_t>((sum + colours / 2) / colours);
            if (hasAlpha)
                image.alpha[i] = p[colours];
        }
    return image;
}
}  // namespace

GrayImage readGrayImage(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        fail(path, 0, "image", "cannot open the file");
    std::error_code error;
    const std::uintmax_t size = std::filesystem::file_size(path, error);
    if (!error && size > limits::maxFileBytes)
        fail(path, 0, "file",
             "the file has " + std::to_string(size) + " bytes; the limit is " +
                 std::to_string(limits::maxFileBytes) + " (" + std::to_string(limits::maxFileBytes >> 20) +
                 " MiB)");
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.size() >= 2 && bytes[0] == 'P' && (bytes[1] == '5' || bytes[1] == '2'))
        return readPgm(path, bytes);
    if (bytes.size() >= 8 && png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) == 0)
        return readPng(path);
    if (bytes.size() >= 2 && bytes[0] == 'P' && bytes[1] >= '1' && bytes[1] <= '6')
        fail(path, 1, "format",
             std::string("a P") + bytes[1] + " Netpbm file; only grey-level PGM (P5, P2) and PNG are read");
    fail(path, 0, "format", "neither a PGM (P5, P2) nor a PNG image");
}
}  // namespace ompl_cdr::detail
