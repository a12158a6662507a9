#pragma once
// PNG files through libpng. Images are top row first (see image.hpp); no flipping happens here.

#include <string>

#include "render/image.hpp"

namespace pdw::render {

/// Writes an 8-bit RGB PNG atomically (a temporary beside `path`, renamed on success), so that a
/// failure never leaves a half-written file under `path`. Throws std::runtime_error on I/O failure.
void WritePng(const std::string& path, const Image& image);

/// Reads a PNG (any bit depth or colour type libpng can convert) into 8-bit RGB.
/// Throws pdw::InputError naming the file if it is missing or not a PNG.
Image ReadPng(const std::string& path);

}  // namespace pdw::render
