// The figures' shared style: stage classification, log ticks and point-label placement.
#include "apps/compare/plot_style.h"

#include <algorithm>
#include <iterator>
#include <regex>

#include <gtest/gtest.h>

namespace shadowlab::compare {
namespace {

TEST(PlotStyle, PassesFallIntoStages) {
    EXPECT_EQ(passStage("izb.traverse"), PassStage::Traverse);
    EXPECT_EQ(passStage("izb.layers.cull.clear"), PassStage::Cull);
    EXPECT_EQ(passStage("cascades.density.count"), PassStage::Debug);
    EXPECT_EQ(passStage("izb.stats.duality"), PassStage::Debug);
    EXPECT_EQ(passStage("shadowmap.blur_x"), PassStage::Resolve);
    EXPECT_EQ(passStage("cascades.depth"), PassStage::Depth);
    EXPECT_EQ(passStage("upload.visibility/raytraced"), PassStage::Apply);
    EXPECT_EQ(passStage("izb.build"), PassStage::Build);
    EXPECT_EQ(passStage("shadowmap.fit"), PassStage::Build);
    // Shades of one stage differ; every family keeps one colour.
    EXPECT_NE(stageColour(PassStage::Build, 0, 3), stageColour(PassStage::Build, 2, 3));
    EXPECT_EQ(familyColour("izb"), "#1f77b4");
    EXPECT_EQ(familyColour("mytechnique"), familyColour("mytechnique"));
}

int labelledTicks(const std::string& tics) {
    const std::string list = tics.substr(0, tics.find(')'));
    static const std::regex kLabel("'[^']*' ");
    return int(std::distance(std::sregex_iterator(list.begin(), list.end(), kLabel),
                             std::sregex_iterator()));
}

TEST(PlotStyle, LogTicksAreLabelledOnNarrowAndWideRanges) {
    // Less than a decade: 2, 5 (gnuplot alone labels none or one).
    const std::string narrow = logTics('y', 1.5, 8.0);
    EXPECT_NE(narrow.find("'2' 2"), std::string::npos) << narrow;
    EXPECT_NE(narrow.find("'5' 5"), std::string::npos) << narrow;
    EXPECT_GE(labelledTicks(narrow), 2);
    // Six decades: thinned to the powers of ten, with short exponents below 0.001.
    const std::string wide = logTics('y', 1e-6, 1.0);
    EXPECT_NE(wide.find("'1e-5'"), std::string::npos) << wide;
    EXPECT_EQ(wide.find("'2e-5'"), std::string::npos) << wide;
    EXPECT_NE(wide.find("'0.01'"), std::string::npos) << wide;
    // A zero floor gets its own tick; whole numbers stay whole.
    EXPECT_NE(logTics('y', 1e-3, 1.0, 2e-4).find("'0' 0.0002"), std::string::npos);
    EXPECT_NE(logTics('x', 10.0, 300.0).find("'100' 100"), std::string::npos);
    // Base 2 (resolutions): powers of two.
    EXPECT_NE(logTics('x', 400.0, 5000.0, 0.0, 2).find("'1024' 1024"), std::string::npos);
}

TEST(PlotStyle, LabelsOfCoincidingPointsDoNotOverlap) {
    std::vector<LabelRequest> labels;
    for (int i = 0; i < 12; ++i) labels.push_back({200.0 + i * 0.5, 150.0, 14.0, 13.0});
    const std::vector<LabelPlacement> placed = placeLabels(labels, 500.0, 400.0, 10.0);
    ASSERT_EQ(placed.size(), labels.size());
    for (size_t a = 0; a < placed.size(); ++a) {
        EXPECT_GE(placed[a].x - 7.0, 0.0);
        EXPECT_LE(placed[a].y + 6.5, 400.0);
        for (size_t b = a + 1; b < placed.size(); ++b) {
            const bool apart = std::abs(placed[a].x - placed[b].x) >= 14.0 ||
                               std::abs(placed[a].y - placed[b].y) >= 13.0;
            EXPECT_TRUE(apart) << a << " and " << b;
        }
    }
    // The far ones are tied to their points.
    EXPECT_TRUE(std::any_of(placed.begin(), placed.end(), [](auto p) { return p.leader; }));
}

}  // namespace
}  // namespace shadowlab::compare
