#include "framework/metrics/image_io.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>
#include <set>
#include <stdexcept>
#include <system_error>

#include <ImfChannelList.h>
#include <ImfCompression.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>
#include <ImfStringVectorAttribute.h>

#include "framework/metrics/atomic_file.h"
#include "framework/metrics/png_raw.h"

namespace shadowlab::metrics {

namespace {

namespace fs = std::filesystem;

// Attribute holding the caller's channel order (EXR itself sorts channels by name).
constexpr const char* kChannelOrderAttribute = "shadowlab.channelOrder";
// Largest image we read or write: 2^31 floats (8 GiB), far above any frame, below size_t limits.
constexpr uint64_t kMaxValues = uint64_t(1) << 31;

[[noreturn]] void fail(const char* verb, const char* what, const fs::path& path,
                       const std::string& problem) {
    throw std::runtime_error(std::string("cannot ") + verb + " " + what + " '" + path.string() +
                             "': " + problem + ".");
}

// Shape checks shared by the writers; messages are clauses for fail().
std::string shapeProblem(const ImageF& image) {
    if (image.width == 0 || image.height == 0 || image.channels == 0) {
        return "the image is empty (" + std::to_string(image.width) + "x" +
               std::to_string(image.height) + "x" + std::to_string(image.channels) + ")";
    }
    if (image.width > uint32_t(std::numeric_limits<int>::max()) ||
        image.height > uint32_t(std::numeric_limits<int>::max()) ||
        uint64_t(image.width) * image.height * image.channels > kMaxValues) {
        return "the image is too large";
    }
    if (!image.consistent()) {
        return "data holds " + std::to_string(image.data.size()) + " values, not width*height*" +
               "channels = " + std::to_string(image.pixelCount() * image.channels);
    }
    return {};
}

void requireReadable(const fs::path& path, const char* what) {
    std::error_code ec;
    if (!fs::exists(path, ec)) fail("read", what, path, "the file does not exist");
    if (fs::is_directory(path, ec)) fail("read", what, path, "it is a folder");
}

std::vector<std::string> defaultChannelNames(uint32_t channels) {
    switch (channels) {
        case 1:
            return {"Y"};
        case 2:
            return {"Y", "A"};
        case 3:
            return {"R", "G", "B"};
        case 4:
            return {"R", "G", "B", "A"};
        default:
            return {};
    }
}

// Orders `names` (file order) as documented in readExr.
std::vector<std::string> orderChannels(const std::vector<std::string>& names,
                                       const Imf::Header& header) {
    const std::set<std::string> present(names.begin(), names.end());
    if (const auto* attr =
            header.findTypedAttribute<Imf::StringVectorAttribute>(kChannelOrderAttribute)) {
        const std::vector<std::string>& saved = attr->value();
        if (saved.size() == names.size() &&
            std::set<std::string>(saved.begin(), saved.end()) == present) {
            return saved;
        }
    }
    static const std::vector<std::string> kCanonical[] = {{"R", "G", "B", "A"}, {"Y", "A"}};
    for (const std::vector<std::string>& canonical : kCanonical) {
        std::vector<std::string> ordered;
        for (const std::string& c : canonical)
            if (present.count(c)) ordered.push_back(c);
        if (ordered.size() == names.size()) return ordered;
    }
    return names;
}

uint8_t quantize8(float v) {
    if (!std::isfinite(v)) return 0;  // documented: NaN/Inf -> 0
    return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

uint16_t quantize16(float v) {
    if (!std::isfinite(v)) return 0;
    return static_cast<uint16_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 65535.0f));
}

// Writes `job` to `tmp` with libpng; throws a clause-style runtime_error on failure.
void writePngFile(const fs::path& tmp, detail::PngWriteJob& job) {
    job.file = std::fopen(tmp.c_str(), "wb");
    if (!job.file) {
        throw std::runtime_error("cannot create '" + tmp.string() + "' (" + std::strerror(errno) +
                                 ")");
    }
    const bool ok = detail::writePngRaw(job);
    const bool flushed = std::fflush(job.file) == 0 && !std::ferror(job.file);
    const int err = errno;
    const bool closed = std::fclose(job.file) == 0;
    job.file = nullptr;
    if (!ok) throw std::runtime_error(std::string("libpng failed (") + job.error + ")");
    if (!flushed || !closed) {
        throw std::runtime_error("writing '" + tmp.string() + "' failed (" + std::strerror(err) +
                                 ")");
    }
}

}  // namespace

float linearToSrgb(float linear) {
    if (!(linear > 0.0f)) return 0.0f;
    if (linear >= 1.0f) return 1.0f;
    return linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

float srgbToLinear(float encoded) {
    if (!(encoded > 0.0f)) return 0.0f;
    if (encoded >= 1.0f) return 1.0f;
    return encoded <= 0.04045f ? encoded / 12.92f : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

// ---------------------------------------------------------------------------------------------
// EXR

void writeExr(const fs::path& path, const ImageF& image,
              const std::vector<std::string>& channelNames, const ExrAttributes& attributes) {
    constexpr const char* kWhat = "EXR image";
    if (const std::string p = shapeProblem(image); !p.empty()) fail("write", kWhat, path, p);
    std::vector<std::string> names =
        channelNames.empty() ? defaultChannelNames(image.channels) : channelNames;
    if (names.size() != image.channels) {
        fail("write", kWhat, path,
             std::to_string(image.channels) + " channels need " +
                 (channelNames.empty() ? std::string("explicit channel names")
                                       : std::to_string(image.channels) + " names, got " +
                                             std::to_string(channelNames.size())));
    }
    std::set<std::string> unique;
    for (const std::string& n : names) {
        if (n.empty()) fail("write", kWhat, path, "a channel name is empty");
        if (!unique.insert(n).second) fail("write", kWhat, path, "channel '" + n + "' repeats");
    }

    writeFileAtomic(path, kWhat, [&](const fs::path& tmp) {
        Imf::Header header(int(image.width), int(image.height));
        header.compression() = Imf::ZIP_COMPRESSION;  // lossless, good on smooth float data
        for (const std::string& n : names) header.channels().insert(n, Imf::Channel(Imf::FLOAT));
        header.insert(kChannelOrderAttribute, Imf::StringVectorAttribute(names));
        for (const auto& [name, value] : attributes)
            header.insert(name, Imf::StringAttribute(value));

        const size_t xStride = sizeof(float) * image.channels;
        const size_t yStride = xStride * image.width;
        Imf::FrameBuffer frame;
        for (uint32_t c = 0; c < image.channels; ++c) {
            // OpenEXR only reads through the pointer when writing; the cast is its API's.
            char* base = reinterpret_cast<char*>(const_cast<float*>(image.data.data() + c));
            frame.insert(names[c], Imf::Slice(Imf::FLOAT, base, xStride, yStride));
        }
        Imf::OutputFile file(tmp.c_str(), header);
        file.setFrameBuffer(frame);
        file.writePixels(int(image.height));
    });
}

ImageF readExr(const fs::path& path, std::vector<std::string>* channelNames,
               ExrAttributes* attributes) {
    constexpr const char* kWhat = "EXR image";
    requireReadable(path, kWhat);
    try {
        Imf::InputFile file(path.c_str());
        const Imf::Header& header = file.header();
        const Imath::Box2i dw = header.dataWindow();
        const int64_t w = int64_t(dw.max.x) - dw.min.x + 1;
        const int64_t h = int64_t(dw.max.y) - dw.min.y + 1;

        std::vector<std::string> fileOrder;
        for (auto it = header.channels().begin(); it != header.channels().end(); ++it) {
            if (it.channel().xSampling != 1 || it.channel().ySampling != 1) {
                fail(
                    "read", kWhat, path,
                    std::string("channel '") + it.name() + "' is subsampled, which is unsupported");
            }
            fileOrder.emplace_back(it.name());
        }
        if (fileOrder.empty()) fail("read", kWhat, path, "it has no channels");
        if (w <= 0 || h <= 0 || uint64_t(w) * uint64_t(h) * fileOrder.size() > kMaxValues) {
            fail("read", kWhat, path, "its data window is empty or too large");
        }
        const std::vector<std::string> names = orderChannels(fileOrder, header);

        ImageF image(uint32_t(w), uint32_t(h), uint32_t(names.size()));
        const size_t xStride = sizeof(float) * image.channels;
        const size_t yStride = xStride * image.width;
        Imf::FrameBuffer frame;
        for (uint32_t c = 0; c < image.channels; ++c) {
            // Slice::Make offsets the pointer by the data window origin without UB.
            frame.insert(names[c],
                         Imf::Slice::Make(Imf::FLOAT, image.data.data() + c, dw, xStride, yStride));
        }
        file.setFrameBuffer(frame);
        file.readPixels(dw.min.y, dw.max.y);
        if (channelNames) *channelNames = names;
        if (attributes) {
            attributes->clear();
            for (auto it = header.begin(); it != header.end(); ++it) {
                if (const auto* a = dynamic_cast<const Imf::StringAttribute*>(&it.attribute()))
                    (*attributes)[it.name()] = a->value();
            }
        }
        return image;
    } catch (const std::exception& e) {
        // Our own fail() messages pass through; OpenEXR's (Iex) become one sentence about the file.
        if (std::strncmp(e.what(), "cannot read", 11) == 0) throw;
        fail("read", kWhat, path, detail::asClause(e.what()));
    }
}

// ---------------------------------------------------------------------------------------------
// PNG

void writePng8(const fs::path& path, const ImageF& image, bool srgbEncode) {
    constexpr const char* kWhat = "PNG image";
    if (const std::string p = shapeProblem(image); !p.empty()) fail("write", kWhat, path, p);
    if (image.channels > 4) {
        fail("write", kWhat, path,
             "PNG holds 1 to 4 channels, the image has " + std::to_string(image.channels));
    }
    const uint32_t ch = image.channels;
    const bool hasAlpha = ch == 2 || ch == 4;
    std::vector<uint8_t> bytes(image.data.size());
    for (size_t i = 0; i < bytes.size(); ++i) {
        const bool isAlpha = hasAlpha && (i % ch) == ch - 1;
        float v = image.data[i];
        if (srgbEncode && !isAlpha && std::isfinite(v)) v = linearToSrgb(v);
        bytes[i] = quantize8(v);
    }
    detail::PngWriteJob job;
    job.width = image.width;
    job.height = image.height;
    job.channels = ch;
    job.bitDepth = 8;
    job.srgbTag = srgbEncode;
    job.bytes = bytes.data();
    writeFileAtomic(path, kWhat, [&](const fs::path& tmp) { writePngFile(tmp, job); });
}

void writePng16Grey(const fs::path& path, const ImageF& image) {
    constexpr const char* kWhat = "PNG image";
    if (const std::string p = shapeProblem(image); !p.empty()) fail("write", kWhat, path, p);
    if (image.channels != 1 && image.channels != 2) {
        fail("write", kWhat, path,
             "a 16-bit grey PNG needs 1 channel (or 2, grey and alpha), the image has " +
                 std::to_string(image.channels));
    }
    std::vector<uint8_t> bytes(image.data.size() * 2);
    for (size_t i = 0; i < image.data.size(); ++i) {
        const uint16_t q = quantize16(image.data[i]);
        bytes[2 * i] = uint8_t(q >> 8);  // PNG samples are big-endian
        bytes[2 * i + 1] = uint8_t(q & 0xff);
    }
    detail::PngWriteJob job;
    job.width = image.width;
    job.height = image.height;
    job.channels = image.channels;
    job.bitDepth = 16;
    job.bytes = bytes.data();
    writeFileAtomic(path, kWhat, [&](const fs::path& tmp) { writePngFile(tmp, job); });
}

ImageF readPng(const fs::path& path, uint32_t* bitDepth) {
    constexpr const char* kWhat = "PNG image";
    requireReadable(path, kWhat);
    detail::PngReadJob job;
    job.file = std::fopen(path.c_str(), "rb");
    if (!job.file) fail("read", kWhat, path, std::strerror(errno));

    struct Closer {  // closes the FILE and frees libpng state on every path out
        detail::PngReadJob& job;
        ~Closer() {
            detail::destroyPngRead(job);
            std::fclose(job.file);
        }
    } closer{job};

    if (!detail::readPngHeader(job)) fail("read", kWhat, path, job.error);
    if (job.width == 0 || job.height == 0 ||
        uint64_t(job.width) * job.height * job.channels > kMaxValues) {
        fail("read", kWhat, path, "its size is zero or too large");
    }
    const size_t rowBytes = size_t(job.width) * job.channels * (job.bitDepth / 8);
    if (rowBytes != job.rowBytes) fail("read", kWhat, path, "unexpected row layout");
    std::vector<uint8_t> bytes(rowBytes * job.height);
    std::vector<uint8_t*> rows(job.height);
    for (uint32_t y = 0; y < job.height; ++y) rows[y] = bytes.data() + size_t(y) * rowBytes;
    if (!detail::readPngRows(job, rows.data())) fail("read", kWhat, path, job.error);

    ImageF image(job.width, job.height, job.channels);
    if (job.bitDepth == 16) {
        for (size_t i = 0; i < image.data.size(); ++i) {
            image.data[i] = float((uint32_t(bytes[2 * i]) << 8) | bytes[2 * i + 1]) / 65535.0f;
        }
    } else {
        for (size_t i = 0; i < image.data.size(); ++i) image.data[i] = bytes[i] / 255.0f;
    }
    if (bitDepth) *bitDepth = job.bitDepth;
    return image;
}

}  // namespace shadowlab::metrics
