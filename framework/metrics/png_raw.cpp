#include "framework/metrics/png_raw.h"

#include <csetjmp>
#include <cstring>

#include <png.h>

namespace shadowlab::metrics::detail {

namespace {

template <typename Job>
void copyMessage(Job* job, const char* message) {
    std::strncpy(job->error, message ? message : "unknown error", sizeof(job->error) - 1);
    job->error[sizeof(job->error) - 1] = '\0';
}

void writeErrorFn(png_structp png, png_const_charp message) {
    copyMessage(static_cast<PngWriteJob*>(png_get_error_ptr(png)), message);
    png_longjmp(png, 1);
}

void readErrorFn(png_structp png, png_const_charp message) {
    copyMessage(static_cast<PngReadJob*>(png_get_error_ptr(png)), message);
    png_longjmp(png, 1);
}

void warningFn(png_structp, png_const_charp) {}  // warnings (e.g. odd chunks) are not errors

int colorTypeFor(uint32_t channels) {
    switch (channels) {
        case 1:
            return PNG_COLOR_TYPE_GRAY;
        case 2:
            return PNG_COLOR_TYPE_GRAY_ALPHA;
        case 3:
            return PNG_COLOR_TYPE_RGB;
        default:
            return PNG_COLOR_TYPE_RGB_ALPHA;
    }
}

}  // namespace

bool writePngRaw(PngWriteJob& job) {
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &job, writeErrorFn, warningFn);
    if (!png) {
        copyMessage(&job, "out of memory creating the PNG writer");
        return false;
    }
    png_infop info = png_create_info_struct(png);
    if (!info) {
        png_destroy_write_struct(&png, nullptr);
        copyMessage(&job, "out of memory creating the PNG info");
        return false;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return false;
    }
    png_init_io(png, job.file);
    png_set_IHDR(png, info, job.width, job.height, job.bitDepth, colorTypeFor(job.channels),
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    if (job.srgbTag) png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
    png_write_info(png, info);
    const size_t rowBytes = size_t(job.width) * job.channels * (job.bitDepth / 8);
    for (uint32_t y = 0; y < job.height; ++y) {
        png_write_row(png, job.bytes + size_t(y) * rowBytes);
    }
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    return true;
}

bool readPngHeader(PngReadJob& job) {
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &job, readErrorFn, warningFn);
    if (!png) {
        copyMessage(&job, "out of memory creating the PNG reader");
        return false;
    }
    job.png = png;
    png_infop info = png_create_info_struct(png);
    if (!info) {
        copyMessage(&job, "out of memory creating the PNG info");
        return false;
    }
    job.info = info;
    if (setjmp(png_jmpbuf(png))) return false;  // destroyPngRead frees the state

    png_init_io(png, job.file);
    png_read_info(png, info);
    png_set_expand(png);  // palette -> RGB, grey < 8 bits -> 8 bits, tRNS -> alpha
    png_set_interlace_handling(png);
    png_read_update_info(png, info);

    job.width = png_get_image_width(png, info);
    job.height = png_get_image_height(png, info);
    job.channels = png_get_channels(png, info);
    job.bitDepth = png_get_bit_depth(png, info);
    job.rowBytes = png_get_rowbytes(png, info);
    if ((job.bitDepth != 8 && job.bitDepth != 16) || job.channels < 1 || job.channels > 4) {
        copyMessage(&job, "unsupported PNG layout after expansion");
        return false;
    }
    return true;
}

bool readPngRows(PngReadJob& job, uint8_t* const* rows) {
    png_structp png = static_cast<png_structp>(job.png);
    if (setjmp(png_jmpbuf(png))) return false;
    png_read_image(png, const_cast<png_bytepp>(rows));
    png_read_end(png, nullptr);
    return true;
}

void destroyPngRead(PngReadJob& job) {
    if (!job.png) return;
    png_structp png = static_cast<png_structp>(job.png);
    png_infop info = static_cast<png_infop>(job.info);
    png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
    job.png = nullptr;
    job.info = nullptr;
}

}  // namespace shadowlab::metrics::detail
