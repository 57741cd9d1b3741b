#pragma once
// Image files: OpenEXR (32-bit float, lossless, keeps NaN/Inf) for data and G-buffer dumps, PNG
// for reports and quick looks. Every write is atomic (see atomic_file.h): it goes to
// a temporary beside `path` and is renamed over `path` only when complete. Every failure, read or
// write, throws std::runtime_error with one sentence naming the file and the problem.

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "framework/metrics/image.h"

namespace shadowlab::metrics {

// String attributes of an EXR header beyond the ones the format and readExr use, by name (e.g.
// what a cached image was computed from: techniques/reference/reference_cache.h).
using ExrAttributes = std::map<std::string, std::string>;

// Writes all channels as 32-bit float (ZIP compression, lossless: values including NaN/Inf
// round-trip bit for bit). Channel names, when empty, default by channel count: 1 -> "Y",
// 2 -> "Y","A", 3 -> "R","G","B", 4 -> "R","G","B","A"; otherwise channelNames.size() must equal
// image.channels and the names must be unique and non-empty (e.g. {"visibility"} or
// {"X","Y","Z"} for a position dump). Any channel count >= 1 is allowed with explicit names.
// EXR stores channels sorted by name, so the given order is also saved in a string attribute
// ("shadowlab.channelOrder") that readExr uses to restore it. `attributes` are stored as string
// attributes of the header.
void writeExr(const std::filesystem::path& path, const ImageF& image,
              const std::vector<std::string>& channelNames = {},
              const ExrAttributes& attributes = {});

// Reads every channel as 32-bit float (half and uint channels are converted). Channel order:
// the saved shadowlab order if present, else R,G,B,A order when the channels are a subset of
// those (Y before A likewise), else the file's (alphabetical) order. Pixels outside the data
// window are not represented: the image is the data window. channelNames (optional) receives
// the names in the returned order; attributes (optional) every string attribute of the header.
ImageF readExr(const std::filesystem::path& path, std::vector<std::string>* channelNames = nullptr,
               ExrAttributes* attributes = nullptr);

// 8-bit PNG from 1 (grey), 2 (grey+alpha), 3 (RGB) or 4 (RGBA) channels holding 0..1: each value
// is clamped to [0,1] and rounded to v * 255; NaN and +-Inf are written as 0. With srgbEncode,
// colour channels (not alpha) are treated as linear and encoded with the sRGB transfer curve and
// the file is tagged sRGB; without it, values are written as they are (already display-encoded
// or plain data), untagged.
void writePng8(const std::filesystem::path& path, const ImageF& image, bool srgbEncode = false);

// 16-bit greyscale PNG from a 1-channel image holding 0..1 (e.g. visibility, normalised depth),
// or a 2-channel one (grey and alpha): clamp to [0,1], round(v * 65535); NaN and +-Inf are
// written as 0. No gamma tag: it is data.
void writePng16Grey(const std::filesystem::path& path, const ImageF& image);

// Reads an 8- or 16-bit PNG (palette and low bit depths are expanded) into floats code / max code
// (255 or 65535), no transfer-curve decoding: exactly the inverse of the writers' quantisation.
// Channels: 1 grey, 2 grey+alpha, 3 RGB, 4 RGBA (a tRNS chunk becomes alpha). bitDepth
// (optional) receives the file's bit depth per channel after expansion (8 or 16).
ImageF readPng(const std::filesystem::path& path, uint32_t* bitDepth = nullptr);

// The sRGB transfer curve (IEC 61966-2-1), linear 0..1 -> encoded 0..1, and its inverse.
float linearToSrgb(float linear);
float srgbToLinear(float encoded);

}  // namespace shadowlab::metrics
