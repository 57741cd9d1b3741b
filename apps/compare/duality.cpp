#include "apps/compare/duality.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "framework/metrics/image_io.h"

namespace shadowlab::compare {

using nlohmann::json;

json compareDuality(const metrics::ImageF& list, const metrics::ImageF& density) {
    if (list.channels != 1 || density.channels != 1 || list.width != density.width ||
        list.height != density.height || !list.consistent() || !density.consistent())
        throw std::invalid_argument(
            "compareDuality: the list length and density images must be 1 channel and of one "
            "size");
    struct Bin {
        double sum = 0.0;
        size_t n = 0;
    };
    std::vector<Bin> bins;
    // The two distributions over the same pixels, in power-of-two bins of their own values.
    std::vector<size_t> listHistogram, densityHistogram;
    double maxList = 0.0, maxDensity = 0.0;
    const auto count = [](std::vector<size_t>& h, double v) {
        const size_t b = size_t(std::max(0.0, std::floor(std::log2(std::max(v, 1.0)))));
        if (b >= h.size()) h.resize(b + 1, 0);
        ++h[b];
    };
    double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
    size_t n = 0;
    for (size_t i = 0; i < list.data.size(); ++i) {
        const double y = list.data[i], x = density.data[i];
        if (!(x > 0.0) || !(y > 0.0) || !std::isfinite(x) || !std::isfinite(y)) continue;
        const size_t b = size_t(std::max(0.0, std::floor(std::log2(std::max(x, 1.0)))));
        if (b >= bins.size()) bins.resize(b + 1);
        bins[b].sum += y;
        ++bins[b].n;
        count(listHistogram, y);
        count(densityHistogram, x);
        maxList = std::max(maxList, y);
        maxDensity = std::max(maxDensity, x);
        sx += x;
        sy += y;
        sxx += x * x;
        syy += y * y;
        sxy += x * y;
        ++n;
    }
    double r = 0.0;
    if (n >= 2) {
        const double cov = sxy - sx * sy / double(n);
        const double vx = sxx - sx * sx / double(n), vy = syy - sy * sy / double(n);
        if (vx > 0.0 && vy > 0.0) r = cov / std::sqrt(vx * vy);
    }
    json out = {{"correlation", r},
                {"pixels", n},
                {"max_list_length", maxList},
                {"max_density", maxDensity},
                {"bins", json::array()},
                {"list_histogram", json::array()},
                {"density_histogram", json::array()}};
    for (auto [key, h] : {std::pair{"list_histogram", &listHistogram},
                          std::pair{"density_histogram", &densityHistogram}}) {
        for (size_t b = 0; b < h->size(); ++b)
            if ((*h)[b] > 0)
                out[key].push_back({{"from", std::ldexp(1.0, int(b))}, {"pixels", (*h)[b]}});
    }
    for (size_t b = 0; b < bins.size(); ++b) {
        if (bins[b].n == 0) continue;
        out["bins"].push_back(
            {{"density", std::sqrt(std::ldexp(1.0, int(b)) * std::ldexp(1.0, int(b) + 1))},
             {"mean_list_length", bins[b].sum / double(bins[b].n)},
             {"pixels", bins[b].n}});
    }
    return out;
}

void addDuality(json& results, const std::filesystem::path& dir) {
    for (json& view : results["views"]) {
        json pairs = json::array();
        for (const json& a : results["runs"]) {
            if (a.value("view", "") != view["id"] || !a.contains("data") ||
                !a["data"].contains(kListLengthImage))
                continue;
            // A sweep may pair runs explicitly ("duality" in its file); else every density
            // run of the view is a partner.
            const std::string partner = a.value("duality_with", "");
            for (const json& b : results["runs"]) {
                if (b.value("view", "") != view["id"] || !b.contains("data") ||
                    !b["data"].contains(kDensityImage) || (!partner.empty() && b["id"] != partner))
                    continue;
                json d = compareDuality(
                    metrics::readExr(dir / a["data"][kListLengthImage].get<std::string>()),
                    metrics::readExr(dir / b["data"][kDensityImage].get<std::string>()));
                d["list_run"] = a["id"];
                d["density_run"] = b["id"];
                pairs.push_back(std::move(d));
            }
        }
        if (pairs.empty())
            view.erase("duality");
        else
            view["duality"] = std::move(pairs);
    }
}

}  // namespace shadowlab::compare
