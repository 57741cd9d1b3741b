#pragma once
// Internal: thin wrappers over libpng's setjmp/longjmp error handling. The functions that call
// setjmp hold no C++ objects with destructors, so a longjmp out of libpng never skips one; the
// callers own every buffer. Use image_io.h instead.

#include <cstdint>
#include <cstdio>

namespace shadowlab::metrics::detail {

struct PngWriteJob {
    std::FILE* file = nullptr;
    uint32_t width = 0;
    uint32_t height = 0;
    uint32_t channels = 0;           // 1 grey, 2 grey+alpha, 3 RGB, 4 RGBA
    int bitDepth = 8;                // 8 or 16; 16-bit bytes are already big-endian
    bool srgbTag = false;            // write the sRGB (+ gAMA/cHRM fallback) chunks
    const uint8_t* bytes = nullptr;  // height rows of width * channels * bitDepth / 8 bytes
    char error[256] = {};            // libpng's message when a call returns false
};

// Writes the whole image; false with job.error set on failure. Does not close job.file.
bool writePngRaw(PngWriteJob& job);

struct PngReadJob {
    std::FILE* file = nullptr;
    void* png = nullptr;   // png_structp, owned; freed by destroyPngRead
    void* info = nullptr;  // png_infop, owned
    uint32_t width = 0;
    uint32_t height = 0;
    uint32_t channels = 0;  // after expansion: 1..4
    uint32_t bitDepth = 0;  // after expansion: 8 or 16
    size_t rowBytes = 0;
    char error[256] = {};
};

// Reads the header and sets up expansion (palette -> RGB, grey < 8 bits -> 8, tRNS -> alpha,
// interlace handling). False with job.error set on failure.
bool readPngHeader(PngReadJob& job);
// Reads all rows into rows[0..height) (each job.rowBytes long, 16-bit samples big-endian).
bool readPngRows(PngReadJob& job, uint8_t* const* rows);
// Frees libpng state; safe to call more than once and after failures.
void destroyPngRead(PngReadJob& job);

}  // namespace shadowlab::metrics::detail
