#include "apps/compare/report_html_text.h"

namespace shadowlab::compare {

std::string htmlEscape(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (char c : text) {
        switch (c) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            case '\'':
                out += "&#39;";
                break;
            default:
                out += c;
        }
    }
    return out;
}

std::string urlPath(std::string_view relativePath) {
    static const char* kHex = "0123456789ABCDEF";
    std::string out;
    for (unsigned char c : relativePath) {
        const bool keep = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') ||
                          (c >= '0' && c <= '9') || c == '-' || c == '_' || c == '.' || c == '~' ||
                          c == '/';
        if (keep) {
            out += char(c);
        } else {
            out += '%';
            out += kHex[c >> 4];
            out += kHex[c & 15];
        }
    }
    return out;
}

std::string imageFigure(const std::filesystem::path& directory, const std::string& relativePath,
                        const std::string& caption, const std::string& cssClass) {
    std::error_code ec;
    const std::filesystem::path rel(relativePath);
    const bool usable = !relativePath.empty() && rel.is_relative() &&
                        std::filesystem::is_regular_file(directory / rel, ec);
    std::string html = "<figure class=\"" + cssClass + "\">";
    if (usable) {
        const std::string url = htmlEscape(urlPath(relativePath));
        html += "<a href=\"" + url + "\"><img src=\"" + url + "\" alt=\"" + htmlEscape(caption) +
                "\"></a>";
    } else {
        html += "<div class=\"missing\">image missing: " +
                htmlEscape(relativePath.empty() ? "(no path)" : relativePath) + "</div>";
    }
    return html + "<figcaption>" + htmlEscape(caption) + "</figcaption></figure>";
}

std::string plotFigure(const ReportPlot& plot) {
    const std::string url = htmlEscape(urlPath("plots/" + plot.script.name + ".svg"));
    return "<figure class=\"plot\"><a href=\"" + url + "\"><img src=\"" + url + "\" alt=\"" +
           htmlEscape(plot.caption) + "\" width=\"" + std::to_string(plot.script.width) +
           "\" height=\"" + std::to_string(plot.script.height) + "\"></a><figcaption>" +
           htmlEscape(plot.caption) + "</figcaption></figure>\n";
}

}  // namespace shadowlab::compare
