// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "bde/io/image_io.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstring>

#include "bde/core/color.h"
#include "bde/core/error.h"
#include "bde/io/atomic_output.h"
#include "bde/io/file_util.h"

#include "text_scanner.h"

namespace bde::io {

void writePfm(const Image& image, const std::string& path) {
    std::string out =
        "PF\n" + std::to_string(image.width) + " " + std::to_string(image.height) + "\n-1.0\n";
    const std::size_t row = 3 * std::size_t(image.width);
    out.reserve(out.size() + 4 * row * image.height);
    for (int y = image.height - 1; y >= 0; --y)  // PFM stores the bottom row first
        out.append(reinterpret_cast<const char*>(image.pixel(0, y)), 4 * row);
    writeFileAtomically(path, out);
}

Image readPfm(const std::string& path) {
    const FileBytes file = readFileOrStdin(path);
    return readPfmFromMemory(file.view(), path);
}

Image readPfmFromMemory(std::string_view bytes, const std::string& path) {
    detail::TextScanner text(bytes, path);
    if (text.token() != "PF") text.fail("header", "expected a colour PFM ('PF')");
    text.nextLine();
    const int w = text.number<int>("width", "an image width");
    const int h = text.number<int>("height", "an image height");
    text.nextLine();
    const float scale = text.number<float>("scale");
    text.nextLine();
    if (w <= 0 || h <= 0) text.fail("size", "expected a positive width and height");
    const std::size_t left = bytes.size() - text.offset();
    if (std::size_t(w) > left / 12 / std::size_t(h))  // before w h 12 can overflow
        throw InputError(ErrorLocation{path, -1, long(text.offset()), "pixels"},
                         "expected " + std::to_string(w) + " x " + std::to_string(h) +
                             " pixels of 12 bytes, found " + std::to_string(left) + " bytes");
    const std::size_t need = std::size_t(w) * std::size_t(h) * 12;
    if (left != need)
        throw InputError(ErrorLocation{path, -1, long(text.offset()), "pixels"},
                         "expected " + std::to_string(need) + " bytes of pixels, found " +
                             std::to_string(bytes.size() - text.offset()));
    Image image(w, h);
    const char* data = bytes.data() + text.offset();
    for (int y = 0; y < h; ++y) {
        float* dst = image.pixel(0, h - 1 - y);
        std::memcpy(dst, data + std::size_t(y) * w * 12, std::size_t(w) * 12);
        if (scale > 0)  // big endian
            for (int k = 0; k < 3 * w; ++k) {
                unsigned char b[4];
                std::memcpy(b, dst + k, 4);
                std::reverse(b, b + 4);
                std::memcpy(dst + k, b, 4);
            }
    }
    return image;
}

namespace {
void pngWrite(png_structp png, png_bytep data, png_size_t length) {
    static_cast<std::string*>(png_get_io_ptr(png))
        ->append(reinterpret_cast<const char*>(data), length);
}
void pngFlush(png_structp) {}

// libpng reports errors by longjmp to the setjmp below; nothing with a destructor is
// created between the two.
bool encodePng(int width, int height, const std::vector<unsigned char>& pixels, std::string& out) {
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    if (!png) return false;
    png_infop info = png_create_info_struct(png);
    if (!info || setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return false;
    }
    png_set_write_fn(png, &out, pngWrite, pngFlush);
    png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
    png_write_info(png, info);
    for (int y = 0; y < height; ++y)
        png_write_row(png, const_cast<png_bytep>(pixels.data() + 3 * std::size_t(y) * width));
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return true;
}
}  // namespace

void writePng(const Image& image, const std::string& path) {
    Image8 srgb(image.width, image.height);
    for (std::size_t i = 0; i < srgb.rgb.size(); ++i)
        srgb.rgb[i] = static_cast<unsigned char>(std::lround(255.0f * linearToSrgb(image.rgb[i])));
    writePng(srgb, path);
}

void writePng(const Image8& image, const std::string& path) {
    std::string out;
    if (!encodePng(image.width, image.height, image.rgb, out))
        throw InternalError(path + ": libpng failed to encode the image");
    writeFileAtomically(path, out);
}

Image8 readPng(const std::string& path) {
    const FileBytes file = readFileOrStdin(path);
    png_image png{};
    png.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_memory(&png, file.view().data(), file.view().size()))
        throw InputError(inFile(path), std::string("not a readable PNG: ") + png.message);
    png.format = PNG_FORMAT_RGB;
    Image8 image(int(png.width), int(png.height));
    if (!png_image_finish_read(&png, nullptr, image.rgb.data(), 0, nullptr)) {
        const std::string why = png.message;
        png_image_free(&png);
        throw InputError(inFile(path), "not a readable PNG: " + why);
    }
    return image;
}

void writeImage(const Image& image, const std::string& path) {
    auto dot = path.rfind('.');
    std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    if (ext == "pfm") return writePfm(image, path);
    if (ext == "png") return writePng(image, path);
    if (ext == "exr") return writeExr(image, {}, path);
    throw UsageError(path + ": expected an image path ending in .png, .pfm or .exr");
}

}  // namespace bde::io
