// The report's videos (apps/compare/video.h): what ffmpeg wrote, read back with ffprobe.
#include "apps/compare/video.h"

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "apps/compare/process.h"
#include "report_document.h"

namespace shadowlab::compare {
namespace {

namespace fs = std::filesystem;

// ffprobe's "width,height,frames" of the first video stream.
std::string probe(const fs::path& video) {
    const fs::path ffprobe = findOnPath("ffprobe");
    if (ffprobe.empty()) return "no ffprobe";
    const ProcessResult r =
        runIn(fs::current_path(), ffprobe,
              {"ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
               "stream=codec_name,width,height,nb_read_frames", "-of", "csv=p=0",
               fs::absolute(video).string()},
              "ffprobe");
    std::string out = r.output;
    while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
    return out;
}

// A bar moving one pixel per frame over grey: `frames` frames of w x h.
VideoFrames movingBar(uint32_t w, uint32_t h, int frames) {
    VideoFrames v(w, h, 15.0);
    for (int f = 0; f < frames; ++f) {
        metrics::ImageF image(w, h, 3);
        for (uint32_t y = 0; y < h; ++y)
            for (uint32_t x = 0; x < w; ++x)
                for (uint32_t c = 0; c < 3; ++c)
                    image.at(x, y, c) = x == uint32_t(f) ? 1.0f : 0.25f * float(c + 1);
        v.add(image);
    }
    return v;
}

TEST(Video, FramesAreQuantisedLikePngs) {
    VideoFrames v(2, 1, 30.0);
    metrics::ImageF grey(2, 1, 1);
    grey.data = {0.5f, 2.0f};
    v.add(grey);
    metrics::ImageF rgba(2, 1, 4);
    rgba.data = {0.0f, 1.0f, -1.0f, 0.3f, std::nanf(""), 0.2f, 1.0f, 1.0f};
    v.add(rgba);
    EXPECT_EQ(v.count(), 2u);
    const std::vector<uint8_t> want = {128, 128, 128, 255, 255, 255, 0, 255, 0, 0, 51, 255};
    EXPECT_EQ(v.rgb(), want);
    EXPECT_THROW(v.add(metrics::ImageF(3, 1, 1)), std::invalid_argument);
    EXPECT_THROW(v.add(metrics::ImageF(2, 1, 2)), std::invalid_argument);
    EXPECT_THROW(VideoFrames(0, 4, 30.0), std::invalid_argument);
    EXPECT_THROW(VideoFrames(4, 4, 0.0), std::invalid_argument);
}

TEST(Video, EncodesEveryFrameAtDoubleSizeWhenSmall) {
    if (!Ffmpeg::available()) GTEST_FAIL() << "ffmpeg or a font is missing (scripts/setup.sh).";
    testing::TempDir dir;
    const Ffmpeg ffmpeg;
    ffmpeg.encode(movingBar(15, 9, 8), dir.path() / "bar.webm");
    // Odd sizes: doubled, already even.
    EXPECT_EQ(probe(dir.path() / "bar.webm"), "vp9,30,18,8");
    EXPECT_FALSE(fs::exists(dir.path() / "bar.webm.tmp"));
}

TEST(Video, GridPlacesLabelledTilesInRows) {
    if (!Ffmpeg::available()) GTEST_FAIL() << "ffmpeg or a font is missing (scripts/setup.sh).";
    testing::TempDir dir;
    const Ffmpeg ffmpeg;
    std::vector<GridTile> tiles;
    for (int i = 0; i < 3; ++i) {
        const fs::path p = dir.path() / ("t" + std::to_string(i) + ".webm");
        ffmpeg.encode(movingBar(40, 20, 6), p);
        tiles.push_back({p, "tile " + std::to_string(i) + ": izb.grid=512, 'quoted' : x"});
    }
    // Tiles of 80x40 (doubled), two columns: 160x80; with 100 px at most, 50 per tile, whose
    // height 25 becomes the even 26: 100x52.
    ffmpeg.grid(tiles, 2, 1000, dir.path() / "grid.webm");
    EXPECT_EQ(probe(dir.path() / "grid.webm"), "vp9,160,80,6");
    ffmpeg.grid(tiles, 2, 100, dir.path() / "small.webm");
    EXPECT_EQ(probe(dir.path() / "small.webm"), "vp9,100,52,6");
    ffmpeg.grid({tiles[0]}, 4, 1000, dir.path() / "one.webm");
    EXPECT_EQ(probe(dir.path() / "one.webm"), "vp9,80,40,6");
}

TEST(Video, AMissingInputIsOneSentence) {
    if (!Ffmpeg::available()) GTEST_FAIL() << "ffmpeg or a font is missing (scripts/setup.sh).";
    testing::TempDir dir;
    try {
        Ffmpeg().grid({{dir.path() / "absent.webm", "x"}}, 1, 100, dir.path() / "g.webm");
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("cannot encode video"), std::string::npos) << what;
        EXPECT_EQ(what.find('\n'), std::string::npos) << what;
        EXPECT_FALSE(fs::exists(dir.path() / "g.webm"));
    }
}

TEST(Video, LabelsAreOneLineAndCutOnCharacters) {
    EXPECT_EQ(tileLabel("a\nb\tc"), "a b c");
    std::string longText(56, 'x');
    longText += "\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9";  // é: two bytes, the cut falls inside one
    const std::string cut = tileLabel(longText);
    EXPECT_EQ(cut, std::string(56, 'x') + "...");
}

}  // namespace
}  // namespace shadowlab::compare
