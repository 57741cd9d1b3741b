#include "apps/compare/video.h"

#include <stdlib.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "apps/compare/process.h"
#include "framework/metrics/atomic_file.h"

namespace shadowlab::compare {

namespace fs = std::filesystem;

namespace {

constexpr const char* kMissingFfmpeg =
    "cannot encode the report's videos: ffmpeg was not found (install ffmpeg).";
constexpr const char* kMissingFont =
    "cannot label the report's videos: no font was found (install fonts-dejavu-core).";
constexpr const char* kDejaVu = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
// VP9 at constant quality: crf 20 keeps one-pixel shadow edges and error pixels sharp; the
// realtime deadline encodes a 960x540 frame in a few milliseconds on 2 cores.
const std::vector<std::string> kVp9 = {
    "-c:v",     "libvpx-vp9", "-pix_fmt", "yuv420p", "-crf", "20",  "-b:v", "0",   "-deadline",
    "realtime", "-cpu-used",  "8",        "-row-mt", "1",    "-an", "-f",   "webm"};

uint8_t quantize(float v) {
    if (!std::isfinite(v)) return 0;
    return uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

// A filter option value is read up to ':' and ',' unless quoted; a quote cannot be quoted.
bool filterSafe(const std::string& path) {
    return !path.empty() && path.find_first_of("'\\:,[];") == std::string::npos;
}

fs::path findFont() {
    const fs::path fcMatch = findOnPath("fc-match");
    if (!fcMatch.empty()) {
        const ProcessResult r =
            runIn(fs::current_path(), fcMatch, {"fc-match", "-f", "%{file}", "sans"}, "fc-match");
        std::error_code ec;
        if (r.execErrno == 0 && WIFEXITED(r.status) && WEXITSTATUS(r.status) == 0 &&
            filterSafe(r.output) && fs::is_regular_file(r.output, ec))
            return r.output;
    }
    std::error_code ec;
    return fs::is_regular_file(kDejaVu, ec) ? fs::path(kDejaVu) : fs::path();
}

// A folder of its own under the system's temporary folder, removed with the object.
class TempFolder {
  public:
    TempFolder() {
        std::string pattern = (fs::temp_directory_path() / "shadowlab_video_XXXXXX").string();
        if (!::mkdtemp(pattern.data()))
            throw std::runtime_error("cannot encode a video: cannot create a temporary folder.");
        m_path = pattern;
    }
    ~TempFolder() {
        std::error_code ec;
        fs::remove_all(m_path, ec);
    }
    TempFolder(const TempFolder&) = delete;
    TempFolder& operator=(const TempFolder&) = delete;
    const fs::path& path() const { return m_path; }

  private:
    fs::path m_path;
};

// Runs ffmpeg in `folder` with `args` writing `out`'s temporary name, then publishes it.
void runFfmpeg(const fs::path& executable, const fs::path& folder, std::vector<std::string> args,
               const fs::path& out) {
    const fs::path temp = fs::absolute(metrics::atomicTempPath(out));
    std::error_code ec;
    fs::remove(temp, ec);
    args.insert(args.begin(), {"ffmpeg", "-nostdin", "-hide_banner", "-loglevel", "error", "-y"});
    args.push_back(temp.string());
    const ProcessResult run = runIn(folder, executable, args, "ffmpeg");
    if (run.execErrno == ENOENT) throw std::runtime_error(kMissingFfmpeg);
    const bool failed = run.execErrno != 0 || !WIFEXITED(run.status) ||
                        WEXITSTATUS(run.status) != 0 || !nonEmptyFile(temp);
    if (failed) {
        fs::remove(temp, ec);
        throw std::runtime_error("cannot encode video '" + out.string() + "': ffmpeg failed (" +
                                 describeStatus(run.status) + "): " + messageClause(run.output) +
                                 ".");
    }
    metrics::writeFileAtomic(out, "video", [](const fs::path&) {});
}

std::string even(double v) {
    return std::to_string(std::max(2L, 2 * std::lround(v / 2.0)));
}

}  // namespace

VideoFrames::VideoFrames(uint32_t width, uint32_t height, double fps)
    : m_width(width), m_height(height), m_fps(fps) {
    if (width == 0 || height == 0 || !(fps > 0.0))
        throw std::invalid_argument("a video needs a size and a frame rate above 0.");
}

void VideoFrames::add(const metrics::ImageF& image) {
    if (image.width != m_width || image.height != m_height)
        throw std::invalid_argument("a video frame of " + std::to_string(image.width) + "x" +
                                    std::to_string(image.height) + " in a video of " +
                                    std::to_string(m_width) + "x" + std::to_string(m_height) + ".");
    if (image.channels != 1 && image.channels != 3 && image.channels != 4)
        throw std::invalid_argument("a video frame needs 1, 3 or 4 channels, not " +
                                    std::to_string(image.channels) + ".");
    const size_t n = image.pixelCount();
    m_rgb.reserve(m_rgb.size() + n * 3);
    for (size_t i = 0; i < n; ++i) {
        for (uint32_t c = 0; c < 3; ++c) {
            const uint32_t from = image.channels == 1 ? 0 : c;
            m_rgb.push_back(quantize(image.data[i * image.channels + from]));
        }
    }
}

Ffmpeg::Ffmpeg() : m_executable(findOnPath("ffmpeg")), m_font(findFont()) {
    if (m_executable.empty()) throw std::runtime_error(kMissingFfmpeg);
    if (m_font.empty()) throw std::runtime_error(kMissingFont);
}

bool Ffmpeg::available() {
    return !findOnPath("ffmpeg").empty() && !findFont().empty();
}

void Ffmpeg::encode(const VideoFrames& frames, const fs::path& out) const {
    if (frames.count() == 0)
        throw std::invalid_argument("cannot encode video '" + out.string() + "': no frames.");
    TempFolder work;
    const fs::path raw = work.path() / "frames.rgb";
    {
        std::ofstream file(raw, std::ios::binary);
        file.write(reinterpret_cast<const char*>(frames.rgb().data()),
                   std::streamsize(frames.rgb().size()));
        if (!file)
            throw std::runtime_error("cannot encode video '" + out.string() +
                                     "': cannot write its frames to '" + raw.string() + "'.");
    }
    const int scale = frames.width() <= kDoubleBelow ? 2 : 1;
    char rate[32];
    std::snprintf(rate, sizeof rate, "%.17g", frames.fps());
    std::vector<std::string> args = {
        "-f", "rawvideo", "-pix_fmt", "rgb24", "-s",
        std::to_string(frames.width()) + "x" + std::to_string(frames.height()), "-framerate", rate,
        "-i", raw.string(), "-vf",
        // Odd sizes padded to even ones: 4:2:0 needs them.
        "scale=iw*" + std::to_string(scale) + ":ih*" + std::to_string(scale) +
            ":flags=neighbor,pad=ceil(iw/2)*2:ceil(ih/2)*2"};
    args.insert(args.end(), kVp9.begin(), kVp9.end());
    runFfmpeg(m_executable, work.path(), std::move(args), out);
}

void Ffmpeg::grid(const std::vector<GridTile>& tiles, uint32_t columns, uint32_t maxWidth,
                  const fs::path& out) const {
    if (tiles.empty() || columns == 0)
        throw std::invalid_argument("cannot encode video '" + out.string() + "': no tiles.");
    columns = std::min<uint32_t>(columns, uint32_t(tiles.size()));
    TempFolder work;
    // The tile size: the videos' own (all of one view), shrunk to fit the grid's width.
    std::vector<std::string> args;
    std::string filter;
    for (size_t i = 0; i < tiles.size(); ++i) {
        args.insert(args.end(), {"-i", fs::absolute(tiles[i].video).string()});
        const std::string text = "label" + std::to_string(i) + ".txt";
        metrics::writeTextFileAtomic(work.path() / text, tileLabel(tiles[i].label));
        // Each tile: the first video's size, shrunk to fit, labelled in a box.
        filter += "[" + std::to_string(i) + ":v]scale=w='min(iw," + even(maxWidth / columns) +
                  ")':h=-2:flags=neighbor,setsar=1,drawtext=fontfile=" + m_font.string() +
                  ":textfile=" + text +
                  ":expansion=none:x=4:y=4:fontsize=13:fontcolor=white:box=1:boxcolor=black@0.6:"
                  "boxborderw=3[t" +
                  std::to_string(i) + "];";
    }
    if (tiles.size() == 1) {
        filter += "[t0]null[grid]";
    } else {
        std::string layout;
        for (size_t i = 0; i < tiles.size(); ++i) {
            const size_t col = i % columns, row = i / columns;
            // x: the widths of the tiles to the left in this row; y: the heights above.
            std::string x = col == 0 ? "0" : "", y = row == 0 ? "0" : "";
            for (size_t c = 0; c < col; ++c) x += (c ? "+w" : "w") + std::to_string(c);
            for (size_t r = 0; r < row; ++r) y += (r ? "+h" : "h") + std::to_string(r * columns);
            layout += (i ? "|" : "") + x + "_" + y;
            filter += "[t" + std::to_string(i) + "]";
        }
        filter += "xstack=inputs=" + std::to_string(tiles.size()) + ":layout=" + layout +
                  ":fill=black[grid]";
    }
    args.insert(args.end(), {"-filter_complex", filter, "-map", "[grid]"});
    args.insert(args.end(), kVp9.begin(), kVp9.end());
    runFfmpeg(m_executable, work.path(), std::move(args), out);
}

std::string tileLabel(std::string text) {
    for (char& c : text)
        if (c == '\n' || c == '\r' || c == '\t') c = ' ';
    if (text.size() > 60) {
        size_t cut = 57;
        while (cut > 0 && (uint8_t(text[cut]) & 0xC0) == 0x80) --cut;  // not inside a UTF-8 char
        text = text.substr(0, cut) + "...";
    }
    return text;
}

}  // namespace shadowlab::compare
