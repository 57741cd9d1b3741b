#include "apps/compare/results.h"

namespace shadowlab::compare {

nlohmann::json withoutTimings(nlohmann::json results) {
    // The cost model is fitted to the times, so it varies with them.
    results.erase("cost_model");
    if (results.contains("header")) {
        for (const char* key : {"date", "command"}) results["header"].erase(key);
    }
    if (results.contains("runs")) {
        for (nlohmann::json& run : results["runs"]) run.erase("timing");
    }
    if (results.contains("views")) {
        for (nlohmann::json& view : results["views"]) view.erase("reference_ms");
    }
    return results;
}

}  // namespace shadowlab::compare
