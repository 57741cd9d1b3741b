#include "framework/scene/path_safety.h"

#include <cctype>

namespace shadowlab::scene {

namespace {

int hexValue(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

}  // namespace

std::string percentDecode(const std::string& uri) {
    std::string out;
    out.reserve(uri.size());
    for (size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size()) {
            const int hi = hexValue(uri[i + 1]);
            const int lo = hexValue(uri[i + 2]);
            if (hi >= 0 && lo >= 0) {
                out.push_back(static_cast<char>(hi * 16 + lo));
                i += 2;
                continue;
            }
        }
        out.push_back(uri[i]);
    }
    return out;
}

bool isDataUri(const std::string& uri) {
    return uri.rfind("data:", 0) == 0;
}

std::optional<std::string> uriEscapeReason(const std::string& rawUri) {
    if (isDataUri(rawUri)) return std::nullopt;
    const std::string uri = percentDecode(rawUri);
    if (uri.empty()) return std::string("URI is empty");
    if (uri.find('\0') != std::string::npos) return std::string("URI contains a NUL character");
    if (uri[0] == '/' || uri[0] == '\\') return "URI '" + rawUri + "' is an absolute path";
    // A scheme ("file:", "http:") or a drive letter ("C:") before the first separator.
    const size_t colon = uri.find(':');
    const size_t slash = uri.find_first_of("/\\");
    if (colon != std::string::npos && (slash == std::string::npos || colon < slash))
        return "URI '" + rawUri + "' is absolute or names a scheme";
    // Walk the components: the depth below the model's folder may never become negative.
    int depth = 0;
    size_t start = 0;
    while (start <= uri.size()) {
        size_t end = uri.find_first_of("/\\", start);
        if (end == std::string::npos) end = uri.size();
        const std::string part = uri.substr(start, end - start);
        if (part == "..") {
            if (--depth < 0) return "URI '" + rawUri + "' leaves the model's folder";
        } else if (!part.empty() && part != ".") {
            ++depth;
        }
        start = end + 1;
    }
    return std::nullopt;
}

}  // namespace shadowlab::scene
