#include "apps/shadowlab/cli_parser.h"

#include <algorithm>
#include <cstdio>

#include "framework/shadow/params.h"

namespace shadowlab::app {

namespace {

const OptionSpec* findOption(const CommandSpec& command, const std::string& name) {
    for (const OptionSpec& o : command.options)
        if (o.name == name) return &o;
    return nullptr;
}

bool isOption(const std::string& arg) {
    return arg.rfind("--", 0) == 0 || arg == "-h";
}

void applySwitch(const OptionSpec& o, const std::string& name, const std::string* given) {
    if (!given) {
        *o.flag = true;
        return;
    }
    const std::optional<bool> b = shadow::parseBoolText(*given);
    if (!b)
        throw UsageError(name +
                         " is a switch: give it alone, or =true/false (1/0, yes/no, "
                         "on/off), got '" +
                         *given + "'");
    *o.flag = *b;
}

void applyValue(const OptionSpec& o, const std::string& value) {
    // An empty value is never meant ("--out ''" would write into the working folder, or fail
    // deep inside the file system library).
    if (value.empty()) throw UsageError(o.name + " needs a non-empty " + o.valueName);
    o.apply(value);
}

// `text` in lines of at most kWidth columns, broken at spaces.
std::string wrapped(const std::string& text) {
    constexpr size_t kWidth = 96;
    std::string out, line;
    size_t start = 0;
    while (start < text.size()) {
        size_t end = text.find(' ', start);
        if (end == std::string::npos) end = text.size();
        const std::string word = text.substr(start, end - start);
        if (!line.empty() && line.size() + 1 + word.size() > kWidth) {
            out += line + "\n";
            line.clear();
        }
        line += (line.empty() ? "" : " ") + word;
        start = end + 1;
    }
    return out + line + "\n";
}

}  // namespace

bool parseOptions(const CommandSpec& command, const std::vector<std::string>& args) {
    // Help first, wherever it stands: `render --width 0 --help` shows the help, not an error.
    // (No value is ever an option, so "--help" is never one.)
    for (const std::string& arg : args)
        if (arg == "--help" || arg == "-h") return false;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        if (!isOption(arg) && arg.size() > 1 && arg[0] == '-')
            throw UsageError("unknown option '" + arg + "' for " + command.name);
        if (!isOption(arg))
            throw UsageError("unexpected argument '" + arg + "' (" + command.name +
                             " takes options only)");
        const size_t eq = arg.find('=');
        const std::string name = arg.substr(0, eq);
        const std::string* inlineValue = nullptr;
        std::string inlineText;
        if (eq != std::string::npos) {
            inlineText = arg.substr(eq + 1);
            inlineValue = &inlineText;
        }
        const OptionSpec* o = findOption(command, name);
        if (!o) throw UsageError("unknown option '" + name + "' for " + command.name);
        if (o->flag) {
            applySwitch(*o, name, inlineValue);
        } else if (o->list) {
            std::vector<std::string> values;
            if (inlineValue) values.push_back(*inlineValue);
            while (i + 1 < args.size() && !isOption(args[i + 1])) values.push_back(args[++i]);
            if (values.empty()) throw UsageError(name + " needs at least one " + o->valueName);
            for (const std::string& v : values) applyValue(*o, v);
        } else if (inlineValue) {
            applyValue(*o, *inlineValue);
        } else {
            // The next argument is the value unless it is an option: `--out --png-plots` is a
            // forgotten value, not a folder named "--png-plots". ("-3" is a value.)
            if (i + 1 >= args.size() || isOption(args[i + 1]))
                throw UsageError(name + " needs a value (" + name + " " + o->valueName + ")");
            applyValue(*o, args[++i]);
        }
    }
    return true;
}

std::string helpText(const CommandSpec& command) {
    std::string s;
    // A synopsis line that starts with a space continues the one before it.
    for (size_t i = 0; i < command.synopsis.size(); ++i) {
        const bool continued = command.synopsis[i].rfind(' ', 0) == 0;
        s += std::string(i == 0 ? "usage: " : "       ") +
             (continued ? "          " : "shadowlab ") + command.synopsis[i] + "\n";
    }
    s += "\n" + wrapped(command.summary) + "\noptions (--opt VALUE or --opt=VALUE):\n";
    std::vector<std::pair<std::string, std::string>> rows;
    for (const OptionSpec& o : command.options) {
        std::string left =
            o.name + (o.valueName.empty() ? "" : " " + o.valueName) + (o.list ? " ..." : "");
        std::string right = o.help;
        if (!o.defaultText.empty()) right += " (default: " + o.defaultText + ")";
        rows.emplace_back(left, right);
    }
    rows.emplace_back("-h, --help", "print this help and exit");
    size_t width = 0;
    for (const auto& [left, right] : rows) width = std::max(width, left.size());
    for (const auto& [left, right] : rows)
        s += "  " + left + std::string(width - left.size() + 2, ' ') + right + "\n";
    if (!command.notes.empty()) s += "\n";
    for (const std::string& n : command.notes) s += wrapped(n);
    return s;
}

uint32_t parseCount(const std::string& option, const std::string& text, uint32_t min,
                    uint32_t max) {
    size_t used = 0;
    unsigned long v = 0;
    try {
        v = std::stoul(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != text.size() || text.empty() || text[0] == '-' || text[0] == '+' || v < min ||
        v > max)
        throw UsageError(option + " expects an integer in " + std::to_string(min) + ".." +
                         std::to_string(max) + ", got '" + text + "'");
    return static_cast<uint32_t>(v);
}

std::pair<uint32_t, uint32_t> parseSize(const std::string& option, const std::string& text) {
    // The whole text is named: "got '90x3'" of "160x90x3" would say the wrong thing.
    const auto refuse = [&]() -> std::pair<uint32_t, uint32_t> {
        throw UsageError(option + " expects WxH with both in 1..16384, got '" + text + "'");
    };
    const size_t x = text.find('x');
    if (x == std::string::npos) return refuse();
    const std::string w = text.substr(0, x), h = text.substr(x + 1);
    const auto digits = [](const std::string& t) {
        return !t.empty() && t.size() <= 5 &&
               t.find_first_not_of("0123456789") == std::string::npos;
    };
    if (!digits(w) || !digits(h)) return refuse();
    const uint32_t width = uint32_t(std::stoul(w)), height = uint32_t(std::stoul(h));
    if (width == 0 || height == 0 || width > 16384 || height > 16384) return refuse();
    return {width, height};
}

std::pair<std::string, std::vector<std::string>> parseSweepList(const std::string& option,
                                                                const std::string& text) {
    const auto refuse = [&](const std::string& why) {
        throw UsageError(option + " expects NAME=V1,V2,..., got '" + text + "' (" + why + ")");
    };
    const size_t eq = text.find('=');
    if (eq == std::string::npos || eq == 0) refuse("no NAME=");
    std::vector<std::string> values;
    const std::string list = text.substr(eq + 1);
    if (list.empty()) refuse("no values");
    size_t start = 0;
    while (start <= list.size()) {
        size_t comma = list.find(',', start);
        if (comma == std::string::npos) comma = list.size();
        if (comma == start) refuse("an empty value");
        values.push_back(list.substr(start, comma - start));
        start = comma + 1;
    }
    return {text.substr(0, eq), values};
}

}  // namespace shadowlab::app
