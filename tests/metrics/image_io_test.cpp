#include "framework/metrics/image_io.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>

#include "framework/metrics/atomic_file.h"
#include "test_dir.h"

namespace shadowlab::metrics {
namespace {

using ImageIo = testing::TempDirTest;

ImageF randomImage(uint32_t w, uint32_t h, uint32_t c, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> dist(-1e3f, 1e3f);
    ImageF img(w, h, c);
    for (float& v : img.data) v = dist(rng);
    return img;
}

bool bitEqual(const ImageF& a, const ImageF& b) {
    return a.width == b.width && a.height == b.height && a.channels == b.channels &&
           a.data.size() == b.data.size() &&
           std::memcmp(a.data.data(), b.data.data(), a.data.size() * sizeof(float)) == 0;
}

std::string messageOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "<no exception>";
}

TEST(ImageF, IndexingIsRowMajorInterleaved) {
    ImageF img(3, 2, 4);
    EXPECT_EQ(img.data.size(), 24u);
    EXPECT_EQ(img.index(2, 1, 3), (1u * 3 + 2) * 4 + 3);
    img.at(1, 1, 2) = 5.0f;
    EXPECT_EQ(img.pixel(1, 1)[2], 5.0f);
    EXPECT_TRUE(img.consistent());
}

TEST_F(ImageIo, ExrRoundTripIsBitExactForDefaultChannels) {
    for (uint32_t c : {1u, 2u, 3u, 4u}) {
        ImageF img = randomImage(37, 23, c, c);
        // Special values survive in EXR.
        img.data[0] = std::numeric_limits<float>::quiet_NaN();
        img.data[1] = std::numeric_limits<float>::infinity();
        img.data[2] = -std::numeric_limits<float>::infinity();
        img.data[3] = std::numeric_limits<float>::denorm_min();
        img.data[4] = -0.0f;
        const auto path = m_dir / ("img" + std::to_string(c) + ".exr");
        writeExr(path, img);
        std::vector<std::string> names;
        const ImageF back = readExr(path, &names);
        EXPECT_TRUE(bitEqual(img, back)) << c << " channels";
        const std::vector<std::vector<std::string>> expected = {
            {"Y"}, {"Y", "A"}, {"R", "G", "B"}, {"R", "G", "B", "A"}};
        EXPECT_EQ(names, expected[c - 1]);
    }
}

TEST_F(ImageIo, ExrNamedChannelsKeepTheirOrder) {
    const ImageF pos = randomImage(16, 9, 3, 7);
    writeExr(m_dir / "pos.exr", pos, {"X", "Y", "Z"});
    std::vector<std::string> names;
    EXPECT_TRUE(bitEqual(pos, readExr(m_dir / "pos.exr", &names)));
    EXPECT_EQ(names, (std::vector<std::string>{"X", "Y", "Z"}));

    // Not alphabetical: the saved order must win over EXR's sorted channel list.
    const ImageF gbuf = randomImage(8, 8, 3, 8);
    writeExr(m_dir / "g.exr", gbuf, {"visibility", "depth", "list.length"});
    EXPECT_TRUE(bitEqual(gbuf, readExr(m_dir / "g.exr", &names)));
    EXPECT_EQ(names, (std::vector<std::string>{"visibility", "depth", "list.length"}));

    const ImageF vis = randomImage(5, 4, 1, 9);
    writeExr(m_dir / "vis.exr", vis, {"visibility"});
    EXPECT_TRUE(bitEqual(vis, readExr(m_dir / "vis.exr", &names)));
    EXPECT_EQ(names, std::vector<std::string>{"visibility"});

    const ImageF many = randomImage(3, 3, 6, 10);
    writeExr(m_dir / "many.exr", many, {"a", "b", "c", "d", "e", "f"});
    EXPECT_TRUE(bitEqual(many, readExr(m_dir / "many.exr")));
    EXPECT_EQ(listFiles(), (std::vector<std::string>{"g.exr", "many.exr", "pos.exr", "vis.exr"}));
}

TEST_F(ImageIo, ExrStringAttributesRoundTrip) {
    const ImageF vis = randomImage(4, 3, 1, 11);
    const ExrAttributes attributes{{"shadowlab.test", "a;b=0x1.8p+0,"}, {"shadowlab.empty", ""}};
    writeExr(m_dir / "a.exr", vis, {"visibility"}, attributes);
    ExrAttributes back{{"stale", "cleared by readExr"}};
    EXPECT_TRUE(bitEqual(vis, readExr(m_dir / "a.exr", nullptr, &back)));
    EXPECT_EQ(back, attributes);  // only string attributes: the channel order is a vector
    writeExr(m_dir / "none.exr", vis, {"visibility"});
    readExr(m_dir / "none.exr", nullptr, &back);
    EXPECT_TRUE(back.empty());
}

TEST_F(ImageIo, ExrRejectsBadInput) {
    const auto path = m_dir / "bad.exr";
    EXPECT_NE(messageOf([&] { writeExr(path, ImageF(2, 2, 5)); }).find(path.string()),
              std::string::npos);  // 5 channels need names
    EXPECT_THROW(writeExr(path, ImageF(2, 2, 2), {"A", "A"}), std::runtime_error);
    EXPECT_THROW(writeExr(path, ImageF(2, 2, 2), {"A"}), std::runtime_error);
    EXPECT_THROW(writeExr(path, ImageF(0, 2, 1)), std::runtime_error);
    ImageF broken(2, 2, 1);
    broken.data.pop_back();
    EXPECT_THROW(writeExr(path, broken), std::runtime_error);
    EXPECT_TRUE(listFiles().empty());
}

TEST_F(ImageIo, ReadErrorsNameTheFile) {
    const auto missing = m_dir / "missing.exr";
    std::string msg = messageOf([&] { readExr(missing); });
    EXPECT_NE(msg.find(missing.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("does not exist"), std::string::npos) << msg;

    const auto garbage = m_dir / "garbage.exr";
    std::ofstream(garbage) << "this is not an image";
    msg = messageOf([&] { readExr(garbage); });
    EXPECT_EQ(msg.rfind("cannot read EXR image '" + garbage.string() + "'", 0), 0u) << msg;
    msg = messageOf([&] { readPng(garbage); });
    EXPECT_EQ(msg.rfind("cannot read PNG image '" + garbage.string() + "'", 0), 0u) << msg;

    // A truncated PNG fails cleanly too.
    ImageF img(64, 64, 3, 0.5f);
    writePng8(m_dir / "full.png", img);
    std::ifstream in(m_dir / "full.png", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    std::ofstream(m_dir / "cut.png", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
    EXPECT_THROW(readPng(m_dir / "cut.png"), std::runtime_error);
}

TEST_F(ImageIo, Png16RoundTripKeepsValues) {
    ImageF img(300, 7, 1);
    for (size_t i = 0; i < img.data.size(); ++i) img.data[i] = float(i) / float(img.data.size());
    img.data[1] = std::numeric_limits<float>::quiet_NaN();
    img.data[2] = std::numeric_limits<float>::infinity();
    img.data[3] = -0.5f;
    img.data[4] = 2.0f;
    img.data[5] = 1.0f;
    const auto path = m_dir / "vis16.png";
    writePng16Grey(path, img);
    uint32_t depth = 0;
    const ImageF back = readPng(path, &depth);
    EXPECT_EQ(depth, 16u);
    ASSERT_EQ(back.width, img.width);
    ASSERT_EQ(back.height, img.height);
    ASSERT_EQ(back.channels, 1u);
    EXPECT_EQ(back.data[1], 0.0f);  // NaN -> 0
    EXPECT_EQ(back.data[2], 0.0f);  // Inf -> 0
    EXPECT_EQ(back.data[3], 0.0f);  // clamped
    EXPECT_EQ(back.data[4], 1.0f);
    EXPECT_EQ(back.data[5], 1.0f);
    for (size_t i = 6; i < img.data.size(); ++i) {
        EXPECT_EQ(back.data[i], std::round(img.data[i] * 65535.0f) / 65535.0f) << i;
        EXPECT_NEAR(back.data[i], img.data[i], 0.5f / 65535.0f + 1e-7f);
    }
    // Exactly representable codes round-trip exactly, including through a second write.
    writePng16Grey(path, back);
    EXPECT_TRUE(bitEqual(readPng(path), back));
    EXPECT_THROW(writePng16Grey(path, ImageF(2, 2, 3)), std::runtime_error);
}

TEST_F(ImageIo, Png8RoundTripForEveryChannelCount) {
    for (uint32_t c = 1; c <= 4; ++c) {
        ImageF img(17, 5, c);
        for (size_t i = 0; i < img.data.size(); ++i) img.data[i] = float(i % 256) / 255.0f;
        img.data[0] = std::numeric_limits<float>::quiet_NaN();
        const auto path = m_dir / ("rgb" + std::to_string(c) + ".png");
        writePng8(path, img);
        uint32_t depth = 0;
        const ImageF back = readPng(path, &depth);
        EXPECT_EQ(depth, 8u);
        ASSERT_EQ(back.channels, c);
        EXPECT_EQ(back.data[0], 0.0f);
        for (size_t i = 1; i < img.data.size(); ++i) EXPECT_EQ(back.data[i], img.data[i]) << i;
    }
}

TEST_F(ImageIo, Png8SrgbEncodesColourButNotAlpha) {
    ImageF img(4, 1, 4);
    const float linear[4] = {0.0f, 0.002f, 0.214f, 1.0f};
    for (uint32_t x = 0; x < 4; ++x) {
        for (uint32_t c = 0; c < 3; ++c) img.at(x, 0, c) = linear[x];
        img.at(x, 0, 3) = 0.25f;
    }
    writePng8(m_dir / "srgb.png", img, /*srgbEncode=*/true);
    const ImageF back = readPng(m_dir / "srgb.png");
    for (uint32_t x = 0; x < 4; ++x) {
        EXPECT_NEAR(back.at(x, 0, 0), linearToSrgb(linear[x]), 0.5f / 255.0f + 1e-6f);
        EXPECT_NEAR(srgbToLinear(back.at(x, 0, 1)), linear[x], 0.01f);
        EXPECT_EQ(back.at(x, 0, 3), std::round(0.25f * 255.0f) / 255.0f);  // alpha untouched
    }
    EXPECT_NEAR(linearToSrgb(0.214f), 0.5f, 2e-3f);
    EXPECT_NEAR(srgbToLinear(linearToSrgb(0.7f)), 0.7f, 1e-5f);
}

TEST_F(ImageIo, FailedWritesLeaveNoFileAndNameThePath) {
    const auto dir = m_dir / "absent";
    const ImageF img(4, 4, 1, 0.5f);
    for (const auto& [path, write] :
         std::vector<std::pair<std::filesystem::path, std::function<void()>>>{
             {dir / "a.exr", [&] { writeExr(dir / "a.exr", img); }},
             {dir / "b.png", [&] { writePng8(dir / "b.png", img); }},
             {dir / "c.png", [&] { writePng16Grey(dir / "c.png", img); }}}) {
        const std::string msg = messageOf(write);
        EXPECT_NE(msg.find(path.string()), std::string::npos) << msg;
        EXPECT_NE(msg.find("does not exist"), std::string::npos) << msg;
        EXPECT_FALSE(std::filesystem::exists(path));
        EXPECT_FALSE(std::filesystem::exists(atomicTempPath(path)));
    }
    EXPECT_TRUE(listFiles().empty());
    EXPECT_THROW(writePng8(m_dir / "x.png", ImageF(2, 2, 5)), std::runtime_error);
}

TEST_F(ImageIo, SuccessfulWritesLeaveNoTemporary) {
    const ImageF img(8, 8, 1, 0.25f);
    writeExr(m_dir / "v.exr", img);
    writePng8(m_dir / "v8.png", img);
    writePng16Grey(m_dir / "v16.png", img);
    writeExr(m_dir / "v.exr", img);  // overwrite in place
    EXPECT_EQ(listFiles(), (std::vector<std::string>{"v.exr", "v16.png", "v8.png"}));
}

}  // namespace
}  // namespace shadowlab::metrics
